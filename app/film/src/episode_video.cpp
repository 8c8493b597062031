#include "fpas/app/film/episode_video.h"

#include "fpas/common/error.h"
#include "fpas/common/stopwatch.h"

namespace fpas::app {

EpisodeVideo::EpisodeVideo(const worlds::WorldSpec& world, const VehicleShape& vehicle, const VideoSettings& settings)
    : settings_(settings) {
  if (settings_.file.extension() != ".mp4") throw InputError("--video '" + settings_.file.string() + "': the file must end in .mp4");
  if (settings_.fps < 1 || settings_.fps > 240) {
    throw InputError("--video-fps " + std::to_string(settings_.fps) + ": must be from 1 to 240");
  }
  renderer_ = std::make_unique<FrameRenderer>(
      world, vehicle, FrameRenderSettings{settings_.camera, settings_.width, settings_.height, static_cast<double>(settings_.fps)});
  encoder_ = std::make_unique<render::VideoEncoder>(settings_.file, settings_.width, settings_.height, render::VideoOptions{.fps = settings_.fps});
}

EpisodeVideo::~EpisodeVideo() = default;

void EpisodeVideo::Finish() { encoder_->Finish(); }

void EpisodeVideo::Consume(const FrameState& frame) {
  const Stopwatch timer;
  encoder_->AddFrame(renderer_->Render(frame));
  render_s_ += timer.ElapsedSeconds();
}

void FilmEpisodeLog(EpisodeLogReader& log, EpisodeVideo& video) {
  FrameState frame;
  std::int64_t next = 0;
  while (log.Next(&frame)) {
    while (frame.time_s >= static_cast<double>(next) / video.frame_rate_hz()) {
      video.Consume(frame);
      ++next;
    }
  }
}

}  // namespace fpas::app
