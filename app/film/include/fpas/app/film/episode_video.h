#pragma once
// Films an episode: a FrameSink that draws each FrameState (FrameRenderer, OSMesa) and encodes it
// (H.264 MP4). Live, it sits behind a FrameCapture observer; `fpas render` feeds it the frames of
// an episode log.

#include <filesystem>
#include <memory>

#include "fpas/app/film/episode_log.h"
#include "fpas/app/film/frame_renderer.h"
#include "fpas/app/film/frame_state.h"
#include "fpas/render/video_encoder.h"

namespace fpas::app {

struct VideoSettings {
  std::filesystem::path file;
  int fps = 30;
  int width = 1280;
  int height = 720;
  CameraMode camera = CameraMode::kChase;
};

class EpisodeVideo final : public FrameSink {
 public:
  /// Checks the settings and opens the encoder before any simulation work starts. The world is
  /// borrowed and must outlive the video.
  EpisodeVideo(const worlds::WorldSpec& world, const VehicleShape& vehicle, const VideoSettings& settings);
  ~EpisodeVideo() override;

  double frame_rate_hz() const override { return settings_.fps; }
  void Consume(const FrameState& frame) override;
  /// Finishes the file (until then it exists only as FILE.partial).
  void Finish();
  int frames() const { return encoder_->frames(); }
  /// Wall time spent drawing and encoding.
  double render_seconds() const { return render_s_; }

 private:
  VideoSettings settings_;
  std::unique_ptr<FrameRenderer> renderer_;
  std::unique_ptr<render::VideoEncoder> encoder_;
  double render_s_ = 0.0;
};

/// Films a recorded run: the log's frames into the video. Output frame j shows the first logged
/// frame at or after j / fps (the live video's rule), so at the log's own rate every logged frame
/// is one video frame; at another rate logged frames are dropped or repeated.
void FilmEpisodeLog(EpisodeLogReader& log, EpisodeVideo& video);

}  // namespace fpas::app
