#pragma once
// Films an episode: an EpisodeObserver that fills a render::Scene from the episode state at the
// video rate of simulated time, renders it offscreen (OSMesa) and encodes it (H.264 MP4).

#include <filesystem>
#include <memory>
#include <string>

#include "fpas/app/episode.h"
#include "fpas/render/osmesa_renderer.h"
#include "fpas/render/video_encoder.h"

namespace fpas::app {

enum class CameraMode { kChase, kTop, kOverview };

/// "chase" | "top" | "overview"; throws InputError naming the valid ones.
CameraMode ParseCameraMode(const std::string& name);

struct VideoSettings {
  std::filesystem::path file;
  int fps = 30;
  int width = 1280;
  int height = 720;
  CameraMode camera = CameraMode::kChase;
};

/// "WIDTHxHEIGHT"; throws InputError for anything else or an odd size.
void ParseResolution(const std::string& text, int* width, int* height);

class EpisodeVideo final : public EpisodeObserver {
 public:
  /// Checks the settings and opens the encoder before any simulation work starts.
  EpisodeVideo(const worlds::WorldSpec& world, const VideoSettings& settings);
  ~EpisodeVideo() override;

  double frame_rate_hz() const override { return settings_.fps; }
  void OnFrame(const EpisodeView& view) override;
  /// Finishes the file (until then it exists only as FILE.partial).
  void Finish();
  int frames() const { return encoder_->frames(); }
  double render_seconds() const { return render_s_; }

 private:
  render::Camera NextCamera(const EpisodeView& view);

  VideoSettings settings_;
  render::Scene static_scene_;  // terrain and obstacles, built once
  std::shared_ptr<const render::Mesh> wheel_mesh_ = render::UnitCylinder(12);
  std::shared_ptr<const render::Mesh> cylinder_mesh_ = render::UnitCylinder(16);
  std::unique_ptr<render::OsMesaRenderer> renderer_;
  std::unique_ptr<render::VideoEncoder> encoder_;
  bool have_camera_ = false;
  Vec3 smoothed_eye_ = Vec3::Zero();
  Vec3 smoothed_target_ = Vec3::Zero();
  double render_s_ = 0.0;
};

}  // namespace fpas::app
