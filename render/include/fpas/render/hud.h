#pragma once
// Text over a rendered image (Cairo), for the HUD.

#include <string>
#include <vector>

#include "fpas/render/scene.h"

namespace fpas::render {

/// Draws the lines top-left on a translucent panel.
void DrawHud(Image& image, const std::vector<std::string>& lines);

}  // namespace fpas::render
