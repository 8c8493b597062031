#include "image.h"

#include <memory>
#include <string>

#include <stb_image.h>

#include "fpas/common/error.h"
#include "fpas/common/input_file.h"

namespace fpas::worlds {

GrayImage LoadGrayImage(const std::filesystem::path& path, const std::string& referred_by, std::size_t max_pixels) {
  const std::string where = referred_by.empty() ? "" : " (named in " + referred_by + ")";
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throw InputError("image '" + path.string() + "' does not exist" + where);
  CheckInputFile(path, "image");
  int width = 0, height = 0, channels = 0;
  if (!stbi_info(path.c_str(), &width, &height, &channels)) {
    throw InputError("image '" + path.string() + "' cannot be read: " + stbi_failure_reason() + where);
  }
  if (static_cast<double>(width) * height > static_cast<double>(max_pixels)) {
    throw InputError("image '" + path.string() + "' has " + std::to_string(width) + " x " + std::to_string(height) +
                     " pixels, more than the limit of " + std::to_string(max_pixels) + where);
  }
  std::unique_ptr<stbi_uc, void (*)(void*)> data(stbi_load(path.c_str(), &width, &height, &channels, 1), stbi_image_free);
  if (!data) {
    throw InputError("image '" + path.string() + "' cannot be read: " + stbi_failure_reason() + where);
  }
  GrayImage image;
  image.width = width;
  image.height = height;
  image.pixels.assign(data.get(), data.get() + static_cast<std::size_t>(width) * height);
  return image;
}

}  // namespace fpas::worlds
