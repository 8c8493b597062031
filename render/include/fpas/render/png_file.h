#pragma once
// Writing a Cairo surface as PNG without leaving a half-written file under the final name.

#include <cairo.h>

#include <filesystem>

namespace fpas::render {

/// Writes FILE.partial, then renames it. Throws InputError when it cannot.
void WriteSurfacePng(cairo_surface_t* surface, const std::filesystem::path& file);

}  // namespace fpas::render
