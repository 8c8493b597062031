#include "fpas/render/png_file.h"

#include <system_error>

#include "fpas/common/error.h"
#include "fpas/common/output_file.h"

namespace fpas::render {

void WriteSurfacePng(cairo_surface_t* surface, const std::filesystem::path& file) {
  CheckOutputFile(file, "PNG");
  const std::filesystem::path partial = PartialPathOf(file);
  cairo_surface_flush(surface);
  if (cairo_surface_write_to_png(surface, partial.c_str()) != CAIRO_STATUS_SUCCESS) {
    RemovePartialFile(file);
    throw InputError("cannot write PNG '" + file.string() + "'");
  }
  CommitPartialFile(file, "PNG");
}

}  // namespace fpas::render
