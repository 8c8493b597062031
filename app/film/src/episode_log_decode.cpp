// Reading the episode log's records: the schema (episode_log_schema.h) walked with FrameGet, which
// holds every value to what the writer could have written, so a corrupt or hostile file is a
// FormatError, never a hang, a crash or an allocation the file does not back.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <string>

#include "episode_log_schema.h"

namespace fpas::app {

std::array<std::int64_t, 3> PredictLidarOffset(const std::vector<LidarOffset>& list, std::size_t i) {
  const auto at = [&](std::size_t j, std::size_t k) { return static_cast<std::int64_t>(list[j][k]); };
  std::array<std::int64_t, 3> guess{0, 0, 0};
  if (i == 0) return guess;
  bool smooth = i >= 3;
  for (std::size_t k = 0; k < 3 && smooth; ++k) smooth = std::abs(at(i - 1, k) - (2 * at(i - 2, k) - at(i - 3, k))) <= 4;
  for (std::size_t k = 0; k < 3; ++k) guess[k] = smooth ? 2 * at(i - 1, k) - at(i - 2, k) : at(i - 1, k);
  return guess;
}

std::string SecondsText(double t_s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g s", t_s);
  return text;
}

namespace {

[[noreturn]] void Corrupt(const std::string& what) { throw FormatError("is corrupt: " + what); }

/// An int32 field stored as a difference.
std::int32_t ToInt32(std::int64_t v, const char* what) {
  if (v < std::numeric_limits<std::int32_t>::min() || v > std::numeric_limits<std::int32_t>::max()) Corrupt(std::string(what) + " out of range");
  return static_cast<std::int32_t>(v);
}

/// A difference between two int32s needs at most 33 bits.
constexpr std::int64_t kMaxDelta = std::int64_t{1} << 33;

}  // namespace

/// The decoder's Coder: reads each field into place and checks it.
class FrameGet {
 public:
  FrameGet(ByteReader& r, FrameDecoder* decoder, std::size_t goal_count) : r_(r), decoder_(decoder), goal_count_(goal_count) {}

  std::uint64_t goal_count() const { return goal_count_; }

  // Header fields.
  void String(std::string& s) { s = r_.String(kMaxStringBytes); }
  void U64(std::uint64_t& v) { v = r_.U64(); }
  template <class T, class One>
  void Sequence(std::vector<T>& list, One one) {
    list.resize(r_.Count(kMaxListLength, "a header list"));
    for (T& entry : list) one(*this, entry);
  }
  void Finite(double& v, const char* what) { v = r_.FiniteF64(what); }
  void Range(double& v, double lo, double hi, const char* what) {
    v = r_.F64();
    if (!(v >= lo && v <= hi)) Corrupt(std::string(what) + " " + std::to_string(v) + " out of [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }

  // Frame fields.
  void Time(double& t, double previous_t) {
    t = r_.F64();
    const double latest = static_cast<double>(decoder_->frames_ + 1) / decoder_->header_.frame_rate_hz + kMaxFrameLagS;
    if (!std::isfinite(t) || t < previous_t || t > latest) {
      Corrupt("frame " + std::to_string(decoder_->frames_) + " at time " + SecondsText(t) + " (after " + SecondsText(previous_t) +
              ", at most " + SecondsText(latest) + " at the log's frame rate)");
    }
  }
  template <class Int>
  void Varint(Int& v, std::uint64_t limit) {
    const std::uint64_t n = r_.Varint();
    if (n > limit) Corrupt("a count of " + std::to_string(n) + " (at most " + std::to_string(limit) + ")");
    v = static_cast<Int>(n);
  }
  void F64(double& v) { v = r_.F64(); }  // HUD values, shown as they are
  void F32(float& v) { v = r_.FiniteF32("coordinate"); }
  void Stage(planner::Stage& s) {
    const std::uint8_t stage = r_.U8();
    if (stage > static_cast<std::uint8_t>(planner::Stage::kDirectToGoal)) Corrupt("stage " + std::to_string(stage));
    s = static_cast<planner::Stage>(stage);
  }
  void Vec3f(Eigen::Vector3f& v) { v = r_.FiniteVec3f("coordinate"); }
  void Pose(RigidPose& p) {
    p.translation = r_.FiniteVec3f("pose");
    for (int k = 0; k < 4; ++k) p.rotation.coeffs()[k] = r_.FiniteF32("pose");
  }
  void DeltaFrom(std::int32_t& v, std::int64_t base) { v = ToInt32(base + r_.Zigzag(kMaxDelta, "an index difference"), "an index"); }
  void DeltaBelow(std::int32_t& v, std::int64_t base) { v = ToInt32(base - r_.Zigzag(kMaxDelta, "an index difference"), "an index"); }

  /// `list` holds the previous frame's list on entry.
  template <class T, class One>
  void List(const std::vector<T>& /*previous: already in list*/, std::vector<T>& list, One one) {
    const std::uint64_t keep = r_.Varint();
    if (keep > list.size()) Corrupt("keeps " + std::to_string(keep) + " of " + std::to_string(list.size()) + " entries");
    const std::uint64_t added = r_.Count(kMaxListLength - keep, "a list");
    list.resize(keep + added);
    for (std::size_t i = keep; i < list.size(); ++i) one(*this, list, i);
  }

  void Lidar(const std::vector<LidarOffset>& /*previous: already in list*/, std::vector<LidarOffset>& list) {
    const std::uint64_t header = r_.Varint();
    if (header == 0) return;  // unchanged
    const std::size_t n = r_.Bounded(header - 1, kMaxListLength, "a scan");
    // A residual is a return (int16) minus a guess (at most 3 int16s away): 19 bits.
    std::vector<std::int32_t> residuals(3 * n);
    for (std::int32_t& v : residuals) v = static_cast<std::int32_t>(r_.Zigzag(std::int64_t{1} << 18, "a LiDAR residual"));
    list.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::array<std::int64_t, 3> guess = PredictLidarOffset(list, i);
      for (std::size_t k = 0; k < 3; ++k) list[i][k] = static_cast<std::int16_t>(ToInt16(guess[k] + residuals[k * n + i]));
    }
  }

  void PointsByReference(const std::vector<Eigen::Vector3f>& previous, std::vector<Eigen::Vector3f>& list) {
    const std::uint64_t header = r_.Varint();
    if (header == 0) return;  // unchanged
    const std::size_t n = r_.Bounded(header - 1, kMaxListLength, "a point list");
    list.clear();
    list.reserve(n);
    std::int64_t last = -1;
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t code = r_.Varint();
      if (code == 0) {
        list.push_back(r_.FiniteVec3f("point"));
        continue;
      }
      const std::int64_t j = last + 1 + ZigzagDecode(std::min<std::uint64_t>(code - 1, std::uint64_t{1} << 40));
      if (j < 0 || static_cast<std::uint64_t>(j) >= previous.size()) Corrupt("a reference to point " + std::to_string(j));
      list.push_back(previous[static_cast<std::size_t>(j)]);
      last = j;
    }
  }

  void Trail(const FrameState& /*previous*/, FrameState& f) {
    std::vector<Eigen::Vector3f>& trail = *decoder_->trail_;
    const std::uint64_t added = r_.Count(kMaxListLength - trail.size(), "the trail");
    for (std::uint64_t i = 0; i < added; ++i) trail.push_back(r_.FiniteVec3f("trail point"));
    f.trail = decoder_->trail_;
    f.trail_size = trail.size();
  }

  void Voxels(const FrameState& /*previous*/, FrameState& f) {
    const std::vector<std::uint64_t> removed = SortedKeys();
    const std::vector<std::uint64_t> added = SortedKeys();
    if (!removed.empty() || !added.empty()) {
      const std::vector<std::uint64_t>& before = decoder_->voxels_->keys;
      if (!std::includes(before.begin(), before.end(), removed.begin(), removed.end())) Corrupt("removes voxels it never added");
      std::vector<std::uint64_t> kept, now;
      std::set_difference(before.begin(), before.end(), removed.begin(), removed.end(), std::back_inserter(kept));
      if (kept.size() + added.size() > kMaxListLength) Corrupt("a voxel set over " + std::to_string(kMaxListLength) + " voxels");
      std::set_union(kept.begin(), kept.end(), added.begin(), added.end(), std::back_inserter(now));
      decoder_->voxels_ = std::make_shared<const VoxelSet>(VoxelSet{decoder_->header_.voxel_resolution_m, std::move(now)});
    }
    f.voxels = decoder_->voxels_;
  }

 private:
  static std::int64_t ToInt16(std::int64_t v) {
    if (v < std::numeric_limits<std::int16_t>::min() || v > std::numeric_limits<std::int16_t>::max()) Corrupt("a LiDAR return out of range");
    return v;
  }
  /// Strictly increasing keys, stored as differences.
  std::vector<std::uint64_t> SortedKeys() {
    std::vector<std::uint64_t> keys(r_.Count(kMaxListLength, "a voxel key list"));
    std::uint64_t last = 0;
    for (std::uint64_t& k : keys) {
      const std::uint64_t step = r_.Varint();
      if ((step == 0 && &k != keys.data()) || last + step < last) Corrupt("voxel keys out of order");
      k = last += step;
    }
    return keys;
  }

  ByteReader& r_;
  FrameDecoder* decoder_;
  std::size_t goal_count_;
};

EpisodeLogHeader DecodeHeader(ByteReader& r) {
  if (r.U8() != kHeaderRecord) Corrupt("no header record");
  EpisodeLogHeader h;
  FrameGet get(r, nullptr, 0);
  VisitHeader(get, h);
  return h;
}

FrameDecoder::FrameDecoder(const EpisodeLogHeader& header)
    : header_(header), voxels_(std::make_shared<const VoxelSet>(VoxelSet{header.voxel_resolution_m, {}})) {}

FrameState FrameDecoder::Decode(ByteReader& r, const FrameState& previous) {
  FrameState f = previous;
  FrameGet get(r, this, header_.goals.size());
  VisitFrame(get, previous, f);
  ++frames_;
  return f;
}

}  // namespace fpas::app
