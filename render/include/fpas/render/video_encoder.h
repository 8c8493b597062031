#pragma once
// H.264 (libx264 through the FFmpeg libraries) in an MP4 container, yuv420p so every player
// plays it. Frames are written to FILE.partial and renamed to FILE by Finish(), so an interrupted
// encode never leaves a corrupt file under the final name.

#include <filesystem>
#include <memory>

#include "fpas/render/scene.h"

namespace fpas::render {

struct VideoOptions {
  int fps = 30;
  int crf = 23;                    ///< x264 quality (lower = better, bigger)
  const char* preset = "veryfast";
};

class VideoEncoder {
 public:
  /// Throws InputError when the file cannot be created or the size is odd.
  VideoEncoder(const std::filesystem::path& file, int width, int height, const VideoOptions& options = {});
  ~VideoEncoder();  ///< without Finish(), removes the partial file
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  void AddFrame(const Image& image);
  /// Flushes, writes the trailer and renames the partial file to its final name.
  void Finish();
  int frames() const { return frames_; }

 private:
  struct Codec;
  std::filesystem::path file_;
  std::filesystem::path partial_;
  std::unique_ptr<Codec> codec_;
  int frames_ = 0;
  bool finished_ = false;
};

/// What a video file holds, read back with libavformat (for tests and `fpas render` checks).
struct VideoInfo {
  int width = 0;
  int height = 0;
  int frames = 0;
  std::string codec;
  std::string pixel_format;
  double duration_s = 0.0;
};
VideoInfo ProbeVideo(const std::filesystem::path& file);

}  // namespace fpas::render
