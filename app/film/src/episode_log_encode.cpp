// Writing the episode log's records: the schema (episode_log_schema.h) walked with FramePut.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "episode_log_schema.h"
#include "fpas/common/error.h"

namespace fpas::app {

namespace {

/// Bits of a point, for finding it again in the previous frame's list.
struct PointBits {
  std::size_t operator()(const Eigen::Vector3f& p) const {
    std::uint32_t b[3];
    std::memcpy(b, p.data(), sizeof b);
    return (static_cast<std::size_t>(b[0]) * 73856093u) ^ (static_cast<std::size_t>(b[1]) * 19349663u) ^ (static_cast<std::size_t>(b[2]) * 83492791u);
  }
};

const std::vector<std::uint64_t>& KeysOf(const FrameState& f) {
  static const std::vector<std::uint64_t> kNone;
  return f.voxels != nullptr ? f.voxels->keys : kNone;
}

/// The encoder's Coder: writes each field; refuses what the decoder would refuse. Header problems
/// are the caller's input (InputError), frame problems a bug in whoever builds the frames.
class FramePut {
 public:
  FramePut(ByteWriter& w, std::size_t goal_count, double frame_rate_hz, std::int64_t index)
      : w_(w), goal_count_(goal_count), frame_rate_hz_(frame_rate_hz), index_(index) {}

  std::uint64_t goal_count() const { return goal_count_; }

  // Header fields.
  void String(const std::string& s) {
    if (s.size() > kMaxStringBytes) throw InputError("episode log: a name of " + std::to_string(s.size()) + " bytes is too long");
    w_.String(s);
  }
  void U64(std::uint64_t v) { w_.U64(v); }
  template <class T, class One>
  void Sequence(const std::vector<T>& list, One one) {
    Length(list.size(), "a header list");
    w_.Varint(list.size());
    for (const T& entry : list) one(*this, entry);
  }
  void Finite(double v, const char* what) {
    if (!std::isfinite(v)) throw InputError(std::string("episode log: a non-finite ") + what);
    w_.F64(v);
  }
  void Range(double v, double lo, double hi, const char* what) {
    if (!(v >= lo && v <= hi)) {
      throw InputError("episode log " + std::string(what) + " " + std::to_string(v) + ": must be in [" + std::to_string(lo) + ", " +
                       std::to_string(hi) + "]");
    }
    w_.F64(v);
  }

  // Frame fields.
  void Time(double t, double previous_t) {
    const double latest = static_cast<double>(index_ + 1) / frame_rate_hz_ + kMaxFrameLagS;
    if (!std::isfinite(t) || t < previous_t || t > latest) {
      throw std::logic_error("EpisodeLogWriter: frame " + std::to_string(index_) + " at " + SecondsText(t) + " is out of order or not at the log's frame rate");
    }
    w_.F64(t);
  }
  void Varint(std::uint64_t v, std::uint64_t limit) {
    if (v > limit) throw std::logic_error("EpisodeLogWriter: a frame's count " + std::to_string(v) + " is over " + std::to_string(limit));
    w_.Varint(v);
  }
  void F64(double v) { w_.F64(v); }
  void F32(float v) { w_.F32(v); }
  void Stage(planner::Stage s) { w_.U8(static_cast<std::uint8_t>(s)); }
  void Vec3f(const Eigen::Vector3f& v) { w_.Vec3f(v); }
  void Pose(const RigidPose& p) {
    w_.Vec3f(p.translation);
    for (int k = 0; k < 4; ++k) w_.F32(p.rotation.coeffs()[k]);
  }
  void DeltaFrom(std::int64_t v, std::int64_t base) { w_.Zigzag(v - base); }
  void DeltaBelow(std::int64_t v, std::int64_t base) { w_.Zigzag(base - v); }

  template <class T, class One>
  void List(const std::vector<T>& previous, const std::vector<T>& current, One one) {
    Length(current.size(), "a list");
    const std::size_t limit = std::min(previous.size(), current.size());
    std::size_t keep = 0;
    while (keep < limit && previous[keep] == current[keep]) ++keep;
    w_.Varint(keep);
    w_.Varint(current.size() - keep);
    for (std::size_t i = keep; i < current.size(); ++i) one(*this, current, i);
  }

  /// A scan's returns: "unchanged", or the count and the prediction residuals, all x first, then
  /// all y, then all z (each plane alone compresses better than interleaved).
  void Lidar(const std::vector<LidarOffset>& previous, const std::vector<LidarOffset>& current) {
    if (previous == current) {
      w_.Varint(0);
      return;
    }
    Length(current.size(), "a scan");
    w_.Varint(current.size() + 1);
    std::vector<std::int64_t> residuals(3 * current.size());
    for (std::size_t i = 0; i < current.size(); ++i) {
      const std::array<std::int64_t, 3> guess = PredictLidarOffset(current, i);
      for (std::size_t k = 0; k < 3; ++k) residuals[k * current.size() + i] = current[i][k] - guess[k];
    }
    for (std::int64_t r : residuals) w_.Zigzag(r);
  }

  /// Each entry a reference to the previous list (1 + zigzag(index - (last index + 1)), so a run
  /// in the same order is a run of 1s) or 0 and the point itself.
  void PointsByReference(const std::vector<Eigen::Vector3f>& previous, const std::vector<Eigen::Vector3f>& current) {
    if (previous == current) {
      w_.Varint(0);  // "unchanged"
      return;
    }
    Length(current.size(), "a point list");
    w_.Varint(current.size() + 1);
    std::unordered_map<Eigen::Vector3f, std::int64_t, PointBits> index;
    index.reserve(previous.size());
    for (std::size_t j = 0; j < previous.size(); ++j) index.emplace(previous[j], static_cast<std::int64_t>(j));
    std::int64_t last = -1;
    for (const Eigen::Vector3f& p : current) {
      const auto it = index.find(p);
      if (it == index.end()) {
        w_.Varint(0);
        w_.Vec3f(p);
      } else {
        w_.Varint(1 + ZigzagEncode(it->second - (last + 1)));
        last = it->second;
      }
    }
  }

  void Trail(const FrameState& previous, const FrameState& f) {
    const std::size_t trail_before = previous.trail_size;
    if (f.trail_size < trail_before || (f.trail_size > 0 && (f.trail == nullptr || f.trail->size() < f.trail_size))) {
      throw std::logic_error("EpisodeLogWriter: the trail of a run must only grow");
    }
    Length(f.trail_size, "the trail");
    w_.Varint(f.trail_size - trail_before);
    for (std::size_t i = trail_before; i < f.trail_size; ++i) w_.Vec3f((*f.trail)[i]);
  }

  /// Nothing at all while the map is unchanged.
  void Voxels(const FrameState& previous, const FrameState& f) {
    if (f.voxels == previous.voxels) {
      w_.Varint(0);
      w_.Varint(0);
      return;
    }
    const std::vector<std::uint64_t>& before = KeysOf(previous);
    const std::vector<std::uint64_t>& now = KeysOf(f);
    Length(now.size(), "the voxel set");
    std::vector<std::uint64_t> removed, added;
    std::set_difference(before.begin(), before.end(), now.begin(), now.end(), std::back_inserter(removed));
    std::set_difference(now.begin(), now.end(), before.begin(), before.end(), std::back_inserter(added));
    SortedKeys(removed);
    SortedKeys(added);
  }

 private:
  static void Length(std::size_t n, const char* what) {
    if (n > kMaxListLength) throw std::logic_error("EpisodeLogWriter: " + std::string(what) + " of " + std::to_string(n) + " entries is over the log's limit");
  }
  /// Sorted keys as differences from the one before (small numbers, short varints).
  void SortedKeys(const std::vector<std::uint64_t>& keys) {
    w_.Varint(keys.size());
    std::uint64_t last = 0;
    for (std::uint64_t k : keys) w_.Varint(k - std::exchange(last, k));
  }

  ByteWriter& w_;
  std::size_t goal_count_;
  double frame_rate_hz_;
  std::int64_t index_;
};

}  // namespace

void EncodeHeader(ByteWriter& w, const EpisodeLogHeader& header) {
  w.U8(kHeaderRecord);
  FramePut put(w, header.goals.size(), header.frame_rate_hz, 0);
  VisitHeader(put, header);
}

void EncodeFrame(ByteWriter& w, const EpisodeLogHeader& header, std::int64_t index, const FrameState& previous, const FrameState& f) {
  if (f.voxels != nullptr && f.voxels->resolution_m != header.voxel_resolution_m) {
    throw std::logic_error("EpisodeLogWriter: the voxels' resolution differs from the header's");
  }
  w.U8(kFrameRecord);
  FramePut put(w, header.goals.size(), header.frame_rate_hz, index);
  VisitFrame(put, previous, f);
}

}  // namespace fpas::app
