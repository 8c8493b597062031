// The OSMesa backend and the encoder: pixels where a known object projects, background elsewhere,
// a clip read back with libavformat.

#include <gtest/gtest.h>

#include <filesystem>

#include "fpas/common/error.h"
#include "fpas/render/osmesa_renderer.h"
#include "fpas/render/video_encoder.h"

namespace fpas::render {
namespace {

Scene RedCubeScene() {
  Scene scene;
  scene.background = {0.0f, 0.0f, 1.0f, 1.0f};  // pure blue
  scene.camera.eye_world = Vec3(-10, 0, 3);
  scene.camera.target_world = Vec3(0, 0, 0);
  MeshInstance cube{UnitCube(), Eigen::Isometry3d::Identity(), Vec3::Ones(), {1.0f, 0.0f, 0.0f, 1.0f}};
  cube.T_world_mesh.translation() = Vec3(0, 2, 0);
  scene.meshes.push_back(cube);
  return scene;
}

TEST(OsMesaRenderer, KnownObjectAtItsProjectedPixelBackgroundElsewhere) {
  OsMesaRenderer renderer(320, 240);
  const Scene scene = RedCubeScene();
  const Image& image = renderer.Render(scene);
  ASSERT_EQ(image.width, 320);
  ASSERT_EQ(image.height, 240);
  Vec2 pixel;
  ASSERT_TRUE(ProjectToPixel(scene.camera, 320, 240, Vec3(0, 2, 0), &pixel));
  // The cube centre: red, shaded (the face toward the camera gets the ambient light and no sun).
  const auto cube = image.RgbAt(static_cast<int>(pixel.x()), static_cast<int>(pixel.y()));
  EXPECT_GT(cube[0], 60);
  EXPECT_LT(cube[1], 30);
  EXPECT_LT(cube[2], 30);
  // +y is to the left of a camera looking along +x: the cube is left of centre.
  EXPECT_LT(pixel.x(), 160.0);
  // The mirrored spot on the right is background.
  const auto background = image.RgbAt(320 - static_cast<int>(pixel.x()), static_cast<int>(pixel.y()));
  EXPECT_EQ(background[0], 0);
  EXPECT_EQ(background[1], 0);
  EXPECT_EQ(background[2], 255);
}

TEST(OsMesaRenderer, HudDrawsTextTopLeft) {
  OsMesaRenderer renderer(320, 240);
  Scene scene = RedCubeScene();
  const Image plain = renderer.Render(scene);
  scene.hud_lines = {"t = 12.3 s", "goal 1/3"};
  const Image& with_hud = renderer.Render(scene);
  int changed_top_left = 0, changed_elsewhere = 0;
  for (int y = 0; y < 240; ++y) {
    for (int x = 0; x < 320; ++x) {
      const bool changed = plain.RgbAt(x, y) != with_hud.RgbAt(x, y);
      (x < 160 && y < 60 ? changed_top_left : changed_elsewhere) += changed;
    }
  }
  EXPECT_GT(changed_top_left, 200);
  EXPECT_EQ(changed_elsewhere, 0);
}

TEST(OsMesaRenderer, RejectsOddResolution) { EXPECT_THROW(OsMesaRenderer(321, 240), InputError); }

TEST(VideoEncoder, EncodesAClipThatReadsBack) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "fpas_render_test.mp4";
  std::filesystem::remove(file);
  OsMesaRenderer renderer(320, 240);
  Scene scene = RedCubeScene();
  {
    VideoEncoder encoder(file, 320, 240, {.fps = 10});
    for (int i = 0; i < 25; ++i) {
      scene.camera.eye_world.y() = 0.1 * i;
      encoder.AddFrame(renderer.Render(scene));
    }
    EXPECT_FALSE(std::filesystem::exists(file));  // only the .partial until Finish
    encoder.Finish();
  }
  const VideoInfo info = ProbeVideo(file);
  EXPECT_EQ(info.width, 320);
  EXPECT_EQ(info.height, 240);
  EXPECT_EQ(info.frames, 25);
  EXPECT_EQ(info.codec, "h264");
  EXPECT_EQ(info.pixel_format, "yuv420p");
  EXPECT_NEAR(info.duration_s, 2.5, 0.15);
}

TEST(VideoEncoder, AnAbandonedEncodeLeavesNoFile) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "fpas_render_abandoned.mp4";
  std::filesystem::remove(file);
  {
    OsMesaRenderer renderer(64, 48);
    VideoEncoder encoder(file, 64, 48);
    encoder.AddFrame(renderer.Render(RedCubeScene()));
  }  // destroyed without Finish (as when a run throws)
  EXPECT_FALSE(std::filesystem::exists(file));
  std::filesystem::path partial = file;
  partial += ".partial";
  EXPECT_FALSE(std::filesystem::exists(partial));
}

TEST(VideoEncoder, UnwritablePathIsInputError) {
  EXPECT_THROW(VideoEncoder("/proc/fpas/none.mp4", 64, 48), InputError);
}

}  // namespace
}  // namespace fpas::render
