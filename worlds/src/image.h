#pragma once
// Grey-scale image loading for ROS maps and heightmaps (PGM, PNG, ... via stb_image).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace fpas::worlds {

struct GrayImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  ///< row-major, row 0 at the top of the picture
  std::uint8_t At(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

/// Loads any image stb_image reads as 8-bit grey (colour averaged, alpha dropped). Throws
/// InputError naming the file and, when given, what refers to it (e.g. "map.yaml: image"); an
/// image of more than max_pixels is refused from its header, before its pixels are allocated.
GrayImage LoadGrayImage(const std::filesystem::path& path, const std::string& referred_by, std::size_t max_pixels);

}  // namespace fpas::worlds
