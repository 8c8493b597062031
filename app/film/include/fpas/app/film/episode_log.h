#pragma once
// The episode log (`episode.fpaslog` in a run folder): every video frame of a run as FrameStates,
// so `fpas render` can film the run afterwards without re-running physics or planner.
//
// Layout (docs/rendering.md): the 8 bytes "FPASLOG\0", a little-endian uint32 version, then one
// zlib stream holding a header record, one record per frame and an end record with the frame
// count. Each frame stores only what changed since the previous one: every list is "keep the
// first K entries of the previous frame's list, then append these", the voxel set as keys removed
// and added, the trail as the points added. zlib's checksum and the end record catch a corrupt or
// truncated file. Written to FILE.partial and renamed when finished. The reader holds every
// count, length and time to what the writer could have written (limits in docs/rendering.md).

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "fpas/app/film/frame_state.h"
#include "fpas/worlds/world_source.h"

namespace fpas::app {

class DeflateWriter;

inline constexpr std::uint32_t kEpisodeLogVersion = 1;

struct EpisodeLogHeader {
  worlds::WorldSource world;                     ///< how to load the world again
  std::uint64_t world_fingerprint = 0;   ///< worlds::WorldFingerprint of the world as run
  std::vector<Vec2> goals;               ///< the goal sequence (--goals may override the world's)
  std::string planner;
  std::uint64_t seed = 0;
  VehicleShape vehicle;
  double voxel_resolution_m = 0.3;
  double frame_rate_hz = 30.0;
};

/// Writes the log as frames arrive (compressed on the fly, so memory stays at the zlib window).
class EpisodeLogWriter final : public FrameSink {
 public:
  /// Opens FILE.partial; throws InputError when it cannot or the header is out of range (a frame
  /// rate outside [1, 240]), before any simulation work starts.
  EpisodeLogWriter(const std::filesystem::path& file, const EpisodeLogHeader& header);
  ~EpisodeLogWriter() override;  ///< without Finish(), removes the partial file
  EpisodeLogWriter(const EpisodeLogWriter&) = delete;
  EpisodeLogWriter& operator=(const EpisodeLogWriter&) = delete;

  double frame_rate_hz() const override { return header_.frame_rate_hz; }
  /// Throws std::logic_error for a frame the reader would refuse (out of time order, a trail
  /// that shrinks, a list over the format's limit).
  void Consume(const FrameState& frame) override;
  /// Writes the end record, flushes and renames FILE.partial to FILE.
  void Finish();

  std::int64_t frames() const { return frames_; }
  std::uint64_t compressed_bytes() const { return compressed_bytes_; }
  std::uint64_t raw_bytes() const { return raw_bytes_; }
  /// Wall time spent encoding and compressing.
  double write_seconds() const { return write_s_; }

 private:
  void Emit(bool finish);

  std::filesystem::path file_;
  std::filesystem::path partial_;
  EpisodeLogHeader header_;
  std::ofstream out_;
  std::unique_ptr<DeflateWriter> deflater_;
  std::string pending_;  // encoded, not yet compressed
  FrameState previous_;
  std::int64_t frames_ = 0;
  std::uint64_t compressed_bytes_ = 0;
  std::uint64_t raw_bytes_ = 0;
  double write_s_ = 0.0;
  bool finished_ = false;
};

/// Reads a log back. The constructor reads the whole file once to check it, so a truncated or
/// corrupt log is an InputError naming the file before any rendering starts.
class EpisodeLogReader {
 public:
  explicit EpisodeLogReader(const std::filesystem::path& file);
  ~EpisodeLogReader();
  EpisodeLogReader(const EpisodeLogReader&) = delete;
  EpisodeLogReader& operator=(const EpisodeLogReader&) = delete;

  const EpisodeLogHeader& header() const { return header_; }
  std::int64_t frame_count() const { return frame_count_; }
  /// The next frame, or false after the last one.
  bool Next(FrameState* frame);

 private:
  struct Decoder;
  std::filesystem::path file_;
  EpisodeLogHeader header_;
  std::int64_t frame_count_ = 0;
  std::unique_ptr<Decoder> decoder_;
};

}  // namespace fpas::app
