#include "png_file.h"

#include <system_error>

#include "fpas/common/error.h"

namespace fpas::render {

void WriteSurfacePng(cairo_surface_t* surface, const std::filesystem::path& file) {
  std::filesystem::path partial = file;
  partial += ".partial";
  cairo_surface_flush(surface);
  if (cairo_surface_write_to_png(surface, partial.c_str()) != CAIRO_STATUS_SUCCESS) {
    throw InputError("cannot write PNG '" + file.string() + "'");
  }
  std::error_code error;
  std::filesystem::rename(partial, file, error);
  if (error) throw InputError("cannot move '" + partial.string() + "' to '" + file.string() + "': " + error.message());
}

}  // namespace fpas::render
