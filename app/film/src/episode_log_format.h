#pragma once
// The episode log's format, version 1 (docs/rendering.md): its records, the limits a reader holds
// a file to, and the coding of the header and of a frame, each described once (episode_log_format.cpp)
// for both writing and reading. Private to the film room.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "byte_codec.h"
#include "fpas/app/film/episode_log.h"

namespace fpas::app {

inline constexpr std::array<char, 8> kEpisodeLogMagic = {'F', 'P', 'A', 'S', 'L', 'O', 'G', '\0'};
inline constexpr std::uint8_t kHeaderRecord = 'H';
inline constexpr std::uint8_t kFrameRecord = 'F';
inline constexpr std::uint8_t kEndRecord = 'E';

/// A list longer than this is a corrupt count, not data (a scan has 10^4 returns, a map 10^6
/// voxels); it bounds what one list may allocate (a scan: 2^24 returns, 300 MB while decoding).
inline constexpr std::uint64_t kMaxListLength = std::uint64_t{1} << 24;
/// A world name, file or folder longer than this is corruption.
inline constexpr std::uint64_t kMaxStringBytes = std::uint64_t{1} << 16;
/// The frame rates fpas records at (--record-fps).
inline constexpr double kMinFrameRateHz = 1.0;
inline constexpr double kMaxFrameRateHz = 240.0;
/// Frame i shows the run at the first physics step at or after i / rate; a frame later than
/// (i + 1) / rate + this is corruption (and would make `fpas render` film a gap without end).
inline constexpr double kMaxFrameLagS = 1.0;

/// Return i of a scan predicted from the ones before it. Consecutive returns are neighbouring
/// rays of a ring, so the straight-line extrapolation of the two before is a few cm off on the
/// ground and along walls; after an edge (the last guess missed by more than 4 cm) the previous
/// return alone is the better guess. 30 % smaller than plain differences after zlib.
std::array<std::int64_t, 3> PredictLidarOffset(const std::vector<LidarOffset>& list, std::size_t i);

/// A time for a message ("1e+300 s", "0.1 s").
std::string SecondsText(double t_s);

void EncodeHeader(ByteWriter& w, const EpisodeLogHeader& header);  ///< InputError for a bad header
EpisodeLogHeader DecodeHeader(ByteReader& r);

/// Frame `index` of a log as the changes from `previous` (the frame before, or a default frame).
/// Throws std::logic_error for a frame the reader would refuse (time out of order, a shrinking
/// trail, a list over kMaxListLength).
void EncodeFrame(ByteWriter& w, const EpisodeLogHeader& header, std::int64_t index, const FrameState& previous, const FrameState& f);

/// Decodes frame records in order; holds the trail and voxel set the frames share.
class FrameDecoder {
 public:
  explicit FrameDecoder(const EpisodeLogHeader& header);
  /// The next frame record's body (after its tag): `previous` is the frame before; FormatError
  /// for anything the writer could not have written.
  FrameState Decode(ByteReader& r, const FrameState& previous);
  std::int64_t frames() const { return frames_; }

 private:
  friend class FrameGet;
  EpisodeLogHeader header_;
  std::shared_ptr<std::vector<Eigen::Vector3f>> trail_ = std::make_shared<std::vector<Eigen::Vector3f>>();
  std::shared_ptr<const VoxelSet> voxels_;
  std::int64_t frames_ = 0;
};

}  // namespace fpas::app
