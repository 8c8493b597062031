#include "fpas/app/film/episode_log.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <system_error>
#include <unordered_map>

#include "fpas/common/error.h"
#include "fpas/common/stopwatch.h"

namespace fpas::app {

namespace {

static_assert(std::endian::native == std::endian::little, "the episode log stores numbers little-endian, as in memory");

constexpr std::array<char, 8> kMagic = {'F', 'P', 'A', 'S', 'L', 'O', 'G', '\0'};
constexpr std::uint8_t kHeaderRecord = 'H';
constexpr std::uint8_t kFrameRecord = 'F';
constexpr std::uint8_t kEndRecord = 'E';
/// A list longer than this is a corrupt count, not data (a scan has 10^4 returns, a map 10^6 voxels).
constexpr std::uint64_t kMaxListLength = std::uint64_t{1} << 26;
/// zlib level 3: on forest-small level 6 writes 8 % less (2.58 vs 2.79 MB) in twice the time,
/// level 1 5 % more in about the same time.
constexpr int kCompressionLevel = 3;
constexpr std::size_t kChunkBytes = 1 << 16;

/// A malformed log, found while decoding; turned into an InputError naming the file.
struct LogFormatError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// ---- Encoding --------------------------------------------------------------------------------

class ByteWriter {
 public:
  explicit ByteWriter(std::string& out) : out_(out) {}
  void U8(std::uint8_t v) { out_.push_back(static_cast<char>(v)); }
  void Varint(std::uint64_t v) {
    while (v >= 0x80) {
      out_.push_back(static_cast<char>((v & 0x7f) | 0x80));
      v >>= 7;
    }
    out_.push_back(static_cast<char>(v));
  }
  void Zigzag(std::int64_t v) { Varint((static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63)); }
  void F32(float v) { Raw(v); }
  void F64(double v) { Raw(v); }
  void U64(std::uint64_t v) { Raw(v); }
  void String(const std::string& s) {
    Varint(s.size());
    out_.append(s);
  }
  void Vec3f(const Eigen::Vector3f& v) {
    for (int k = 0; k < 3; ++k) F32(v[k]);
  }
  void Pose(const RigidPose& p) {
    Vec3f(p.translation);
    for (int k = 0; k < 4; ++k) F32(p.rotation.coeffs()[k]);
  }

 private:
  template <class T>
  void Raw(const T& v) {
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  std::string& out_;
};

/// A list as "keep the first K entries of the previous value, then append these".
template <class T, class PutOne>
void PutList(ByteWriter& w, const std::vector<T>& previous, const std::vector<T>& current, PutOne put_one) {
  const std::size_t limit = std::min(previous.size(), current.size());
  std::size_t keep = 0;
  while (keep < limit && previous[keep] == current[keep]) ++keep;
  w.Varint(keep);
  w.Varint(current.size() - keep);
  for (std::size_t i = keep; i < current.size(); ++i) put_one(w, current, i);
}

/// Return i of a scan predicted from the ones before it. Consecutive returns are neighbouring
/// rays of a ring, so the straight-line extrapolation of the two before is a few cm off on the
/// ground and along walls; after an edge (the last guess missed by more than 4 cm) the previous
/// return alone is the better guess. 30 % smaller than plain differences after zlib.
std::array<std::int64_t, 3> PredictLidarOffset(const std::vector<LidarOffset>& list, std::size_t i) {
  const auto at = [&](std::size_t j, std::size_t k) { return static_cast<std::int64_t>(list[j][k]); };
  std::array<std::int64_t, 3> guess{0, 0, 0};
  if (i == 0) return guess;
  bool smooth = i >= 3;
  for (std::size_t k = 0; k < 3 && smooth; ++k) smooth = std::abs(at(i - 1, k) - (2 * at(i - 2, k) - at(i - 3, k))) <= 4;
  for (std::size_t k = 0; k < 3; ++k) guess[k] = smooth ? 2 * at(i - 1, k) - at(i - 2, k) : at(i - 1, k);
  return guess;
}

/// A scan's returns: "unchanged", or the count and the prediction residuals, all x first, then
/// all y, then all z (each plane alone compresses better than interleaved).
void PutLidar(ByteWriter& w, const std::vector<LidarOffset>& previous, const std::vector<LidarOffset>& current) {
  if (previous == current) {
    w.Varint(0);
    return;
  }
  w.Varint(current.size() + 1);
  std::vector<std::int64_t> residuals(3 * current.size());
  for (std::size_t i = 0; i < current.size(); ++i) {
    const std::array<std::int64_t, 3> guess = PredictLidarOffset(current, i);
    for (std::size_t k = 0; k < 3; ++k) residuals[k * current.size() + i] = current[i][k] - guess[k];
  }
  for (std::int64_t r : residuals) w.Zigzag(r);
}

/// Bits of a point, for finding it again in the previous frame's list.
struct PointBits {
  std::size_t operator()(const Eigen::Vector3f& p) const {
    std::uint32_t b[3];
    std::memcpy(b, p.data(), sizeof b);
    return (static_cast<std::size_t>(b[0]) * 73856093u) ^ (static_cast<std::size_t>(b[1]) * 19349663u) ^ (static_cast<std::size_t>(b[2]) * 83492791u);
  }
};

/// A point list whose entries mostly reappear from the previous frame but re-ordered (the RRT
/// re-rooted, the frontier sets recomputed): each entry is a reference to the previous list
/// (1 + zigzag(index - (last index + 1)), so a run in the same order is a run of 1s) or 0 and
/// the point itself.
void PutPointsByReference(ByteWriter& w, const std::vector<Eigen::Vector3f>& previous, const std::vector<Eigen::Vector3f>& current) {
  if (previous == current) {
    w.Varint(0);  // "unchanged"
    return;
  }
  w.Varint(current.size() + 1);
  std::unordered_map<Eigen::Vector3f, std::int64_t, PointBits> index;
  index.reserve(previous.size());
  for (std::size_t j = 0; j < previous.size(); ++j) index.emplace(previous[j], static_cast<std::int64_t>(j));
  std::int64_t last = -1;
  for (const Eigen::Vector3f& p : current) {
    const auto it = index.find(p);
    if (it == index.end()) {
      w.Varint(0);
      w.Vec3f(p);
    } else {
      const std::int64_t step = it->second - (last + 1);
      w.Varint(1 + ((static_cast<std::uint64_t>(step) << 1) ^ static_cast<std::uint64_t>(step >> 63)));
      last = it->second;
    }
  }
}

/// Sorted keys as differences from the one before (small numbers, short varints).
void PutSortedKeys(ByteWriter& w, const std::vector<std::uint64_t>& keys) {
  w.Varint(keys.size());
  std::uint64_t last = 0;
  for (std::uint64_t k : keys) w.Varint(k - std::exchange(last, k));
}

void EncodeHeader(ByteWriter& w, const EpisodeLogHeader& h) {
  w.U8(kHeaderRecord);
  w.String(h.world.world);
  w.U64(h.world.world_seed);
  w.F64(h.world.wall_height_m);
  w.F64(h.world.map_cell_m);
  w.Varint(h.world.mesh_dirs.size());
  for (const std::string& d : h.world.mesh_dirs) w.String(d);
  w.String(h.world.scenario);
  w.U64(h.world_fingerprint);
  w.Varint(h.goals.size());
  for (const Vec2& g : h.goals) {
    w.F64(g.x());
    w.F64(g.y());
  }
  w.String(h.planner);
  w.U64(h.seed);
  const VehicleShape& v = h.vehicle;
  for (double x : {v.body_length_m, v.body_width_m, v.body_height_m, v.ground_clearance_m, v.center_of_mass_height_m, v.wheel_radius_m,
                   v.wheel_width_m}) {
    w.F64(x);
  }
  w.F64(h.voxel_resolution_m);
  w.F64(h.frame_rate_hz);
}

const std::vector<std::uint64_t>& KeysOf(const FrameState& f) {
  static const std::vector<std::uint64_t> kNone;
  return f.voxels != nullptr ? f.voxels->keys : kNone;
}

void EncodeFrame(ByteWriter& w, const FrameState& previous, const FrameState& f) {
  w.U8(kFrameRecord);
  w.F64(f.time_s);
  w.Varint(f.goal_index);
  w.F64(f.travel_distance_m);
  w.F64(f.planner_ms);
  w.U8(static_cast<std::uint8_t>(f.stage));
  w.Varint(f.graph_node_count);
  w.Pose(f.chassis);
  for (const RigidPose& wheel : f.wheels) w.Pose(wheel);

  w.Vec3f(f.lidar_origin_world);
  PutLidar(w, previous.lidar_returns, f.lidar_returns);
  PutPointsByReference(w, previous.local_frontiers, f.local_frontiers);
  PutPointsByReference(w, previous.global_frontiers, f.global_frontiers);
  PutPointsByReference(w, previous.tree_nodes, f.tree_nodes);
  PutList(w, previous.tree_parents, f.tree_parents, [](ByteWriter& out, const std::vector<std::int32_t>& list, std::size_t i) {
    out.Zigzag(static_cast<std::int64_t>(i) - list[i]);  // parents sit close before their children
  });
  PutList(w, previous.graph_nodes, f.graph_nodes, [](ByteWriter& out, const std::vector<Eigen::Vector3f>& list, std::size_t i) {
    out.Vec3f(list[i]);
  });
  PutList(w, previous.graph_edges, f.graph_edges,
          [](ByteWriter& out, const std::vector<std::pair<std::int32_t, std::int32_t>>& list, std::size_t i) {
            const std::int64_t before = i > 0 ? list[i - 1].first : 0;
            out.Zigzag(list[i].first - before);
            out.Zigzag(static_cast<std::int64_t>(list[i].second) - list[i].first);
          });
  PutList(w, previous.path, f.path, [](ByteWriter& out, const std::vector<Eigen::Vector2f>& list, std::size_t i) {
    out.F32(list[i].x());
    out.F32(list[i].y());
  });

  // The trail only grows.
  const std::size_t trail_before = previous.trail_size;
  if (f.trail_size < trail_before || (f.trail_size > 0 && (f.trail == nullptr || f.trail->size() < f.trail_size))) {
    throw std::logic_error("EpisodeLogWriter: the trail of a run must only grow");
  }
  w.Varint(f.trail_size - trail_before);
  for (std::size_t i = trail_before; i < f.trail_size; ++i) w.Vec3f((*f.trail)[i]);

  // The voxel set as keys removed and added (nothing at all while the map is unchanged).
  if (f.voxels == previous.voxels) {
    w.Varint(0);
    w.Varint(0);
  } else {
    const std::vector<std::uint64_t>& before = KeysOf(previous);
    const std::vector<std::uint64_t>& now = KeysOf(f);
    std::vector<std::uint64_t> removed, added;
    std::set_difference(before.begin(), before.end(), now.begin(), now.end(), std::back_inserter(removed));
    std::set_difference(now.begin(), now.end(), before.begin(), before.end(), std::back_inserter(added));
    PutSortedKeys(w, removed);
    PutSortedKeys(w, added);
  }
}

// ---- Decoding --------------------------------------------------------------------------------

/// The decompressed bytes of a log file, after its magic and version.
class Inflater {
 public:
  explicit Inflater(const std::filesystem::path& file) : in_(file, std::ios::binary), in_buf_(kChunkBytes), out_buf_(kChunkBytes) {
    if (!in_) throw InputError("cannot read episode log '" + file.string() + "'");
    std::array<char, 8> magic{};
    std::uint32_t version = 0;
    in_.read(magic.data(), magic.size());
    if (in_.gcount() != static_cast<std::streamsize>(magic.size()) || magic != kMagic) {
      throw InputError("'" + file.string() + "' is not an fpas episode log (no FPASLOG signature)");
    }
    in_.read(reinterpret_cast<char*>(&version), sizeof version);
    if (in_.gcount() != static_cast<std::streamsize>(sizeof version)) throw InputError("episode log '" + file.string() + "' is truncated");
    if (version != kEpisodeLogVersion) {
      throw InputError("episode log '" + file.string() + "' has format version " + std::to_string(version) + "; this fpas reads version " +
                       std::to_string(kEpisodeLogVersion));
    }
    if (inflateInit(&z_) != Z_OK) throw std::runtime_error("zlib: inflateInit failed");
  }
  ~Inflater() { inflateEnd(&z_); }
  Inflater(const Inflater&) = delete;
  Inflater& operator=(const Inflater&) = delete;

  void Read(void* destination, std::size_t n) {
    auto* out = static_cast<std::uint8_t*>(destination);
    while (n > 0) {
      if (out_pos_ == out_end_) Fill();
      const std::size_t k = std::min(n, out_end_ - out_pos_);
      std::memcpy(out, out_buf_.data() + out_pos_, k);
      out_pos_ += k;
      out += k;
      n -= k;
    }
  }

  /// After the end record: the zlib stream (with its checksum) must end here, and the file too.
  void ExpectEnd() {
    if (out_pos_ != out_end_) throw LogFormatError("is corrupt: data after the end record");
    while (!stream_ended_) {
      if (Inflate() > 0) throw LogFormatError("is corrupt: data after the end record");
    }
    if (z_.avail_in != 0 || in_.peek() != std::char_traits<char>::eof()) throw LogFormatError("is corrupt: bytes after the end of the log");
  }

 private:
  void Fill() {
    out_pos_ = out_end_ = 0;
    while (out_end_ == 0) {
      if (stream_ended_) throw LogFormatError("is corrupt: the compressed data ends before the end record");
      out_end_ = Inflate();
    }
  }

  /// One inflate call; returns the bytes produced into out_buf_.
  std::size_t Inflate() {
    if (z_.avail_in == 0) {
      in_.read(reinterpret_cast<char*>(in_buf_.data()), static_cast<std::streamsize>(in_buf_.size()));
      z_.next_in = in_buf_.data();
      z_.avail_in = static_cast<uInt>(in_.gcount());
      if (z_.avail_in == 0) throw LogFormatError("is truncated (the file ends before the end record)");
    }
    z_.next_out = out_buf_.data();
    z_.avail_out = static_cast<uInt>(out_buf_.size());
    const int rc = inflate(&z_, Z_NO_FLUSH);
    if (rc == Z_STREAM_END) {
      stream_ended_ = true;
    } else if (rc != Z_OK && rc != Z_BUF_ERROR) {
      throw LogFormatError(std::string("is corrupt (zlib: ") + (z_.msg != nullptr ? z_.msg : "bad data") + ")");
    }
    return out_buf_.size() - z_.avail_out;
  }

  std::ifstream in_;
  z_stream z_{};
  std::vector<std::uint8_t> in_buf_;
  std::vector<std::uint8_t> out_buf_;
  std::size_t out_pos_ = 0;
  std::size_t out_end_ = 0;
  bool stream_ended_ = false;
};

class ByteReader {
 public:
  explicit ByteReader(Inflater& in) : in_(in) {}
  std::uint8_t U8() { return Raw<std::uint8_t>(); }
  std::uint64_t Varint() {
    std::uint64_t v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      const std::uint8_t byte = U8();
      v |= static_cast<std::uint64_t>(byte & 0x7f) << shift;
      if ((byte & 0x80) == 0) return v;
    }
    throw LogFormatError("is corrupt: an over-long number");
  }
  std::int64_t Zigzag() {
    const std::uint64_t v = Varint();
    return static_cast<std::int64_t>(v >> 1) ^ -static_cast<std::int64_t>(v & 1);
  }
  float F32() { return Raw<float>(); }
  double F64() { return Raw<double>(); }
  std::uint64_t U64() { return Raw<std::uint64_t>(); }
  std::uint64_t Count() {
    const std::uint64_t n = Varint();
    if (n > kMaxListLength) throw LogFormatError("is corrupt: a list of " + std::to_string(n) + " entries");
    return n;
  }
  std::string String() {
    std::string s(Count(), '\0');
    in_.Read(s.data(), s.size());
    return s;
  }
  Eigen::Vector3f Vec3f() {
    Eigen::Vector3f v;
    for (int k = 0; k < 3; ++k) v[k] = F32();
    return v;
  }
  RigidPose Pose() {
    RigidPose p;
    p.translation = Vec3f();
    for (int k = 0; k < 4; ++k) p.rotation.coeffs()[k] = F32();
    return p;
  }

 private:
  template <class T>
  T Raw() {
    T v;
    in_.Read(&v, sizeof v);
    return v;
  }
  Inflater& in_;
};

template <class T, class GetOne>
void GetList(ByteReader& r, std::vector<T>& list, GetOne get_one) {
  const std::uint64_t keep = r.Varint();
  if (keep > list.size()) throw LogFormatError("is corrupt: keeps " + std::to_string(keep) + " of " + std::to_string(list.size()) + " entries");
  list.resize(keep);
  const std::uint64_t added = r.Count();
  list.reserve(keep + added);
  for (std::uint64_t i = 0; i < added; ++i) get_one(r, list);
}

void GetLidar(ByteReader& r, std::vector<LidarOffset>& list) {
  const std::uint64_t header = r.Varint();
  if (header == 0) return;  // unchanged
  if (header - 1 > kMaxListLength) throw LogFormatError("is corrupt: a scan of " + std::to_string(header - 1) + " returns");
  const std::size_t n = header - 1;
  std::vector<std::int64_t> residuals(3 * n);
  for (std::int64_t& v : residuals) v = r.Zigzag();
  list.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::array<std::int64_t, 3> guess = PredictLidarOffset(list, i);
    for (std::size_t k = 0; k < 3; ++k) {
      const std::int64_t v = guess[k] + residuals[k * n + i];
      if (v < std::numeric_limits<std::int16_t>::min() || v > std::numeric_limits<std::int16_t>::max()) {
        throw LogFormatError("is corrupt: a LiDAR return out of range");
      }
      list[i][k] = static_cast<std::int16_t>(v);
    }
  }
}

void GetPointsByReference(ByteReader& r, std::vector<Eigen::Vector3f>& list) {
  const std::uint64_t header = r.Varint();
  if (header == 0) return;  // unchanged
  if (header - 1 > kMaxListLength) throw LogFormatError("is corrupt: a list of " + std::to_string(header - 1) + " entries");
  const std::vector<Eigen::Vector3f> previous = std::move(list);
  list.clear();
  list.reserve(header - 1);
  std::int64_t last = -1;
  for (std::uint64_t i = 0; i + 1 < header; ++i) {
    const std::uint64_t code = r.Varint();
    if (code == 0) {
      list.push_back(r.Vec3f());
      continue;
    }
    const std::uint64_t z = code - 1;
    const std::int64_t j = last + 1 + (static_cast<std::int64_t>(z >> 1) ^ -static_cast<std::int64_t>(z & 1));
    if (j < 0 || static_cast<std::uint64_t>(j) >= previous.size()) throw LogFormatError("is corrupt: a reference to point " + std::to_string(j));
    list.push_back(previous[static_cast<std::size_t>(j)]);
    last = j;
  }
}

std::vector<std::uint64_t> GetSortedKeys(ByteReader& r) {
  std::vector<std::uint64_t> keys(r.Count());
  std::uint64_t last = 0;
  for (std::uint64_t& k : keys) {
    const std::uint64_t step = r.Varint();
    if (step == 0 && &k != keys.data()) throw LogFormatError("is corrupt: voxel keys out of order");
    k = last += step;
  }
  return keys;
}

EpisodeLogHeader DecodeHeader(ByteReader& r) {
  if (r.U8() != kHeaderRecord) throw LogFormatError("is corrupt: no header record");
  EpisodeLogHeader h;
  h.world.world = r.String();
  h.world.world_seed = r.U64();
  h.world.wall_height_m = r.F64();
  h.world.map_cell_m = r.F64();
  h.world.mesh_dirs.resize(r.Count());
  for (std::string& d : h.world.mesh_dirs) d = r.String();
  h.world.scenario = r.String();
  h.world_fingerprint = r.U64();
  h.goals.resize(r.Count());
  for (Vec2& g : h.goals) {
    g.x() = r.F64();
    g.y() = r.F64();
  }
  h.planner = r.String();
  h.seed = r.U64();
  VehicleShape& v = h.vehicle;
  for (double* x : {&v.body_length_m, &v.body_width_m, &v.body_height_m, &v.ground_clearance_m, &v.center_of_mass_height_m,
                    &v.wheel_radius_m, &v.wheel_width_m}) {
    *x = r.F64();
  }
  h.voxel_resolution_m = r.F64();
  h.frame_rate_hz = r.F64();
  if (!(h.voxel_resolution_m > 0.0) || !(h.frame_rate_hz > 0.0)) throw LogFormatError("is corrupt: a non-positive rate or resolution");
  return h;
}

}  // namespace

// ---- Writer ------------------------------------------------------------------------------------

struct EpisodeLogWriter::Deflater {
  z_stream z{};
  std::vector<std::uint8_t> out = std::vector<std::uint8_t>(kChunkBytes);
  Deflater() {
    if (deflateInit(&z, kCompressionLevel) != Z_OK) throw std::runtime_error("zlib: deflateInit failed");
  }
  ~Deflater() { deflateEnd(&z); }
};

EpisodeLogWriter::EpisodeLogWriter(const std::filesystem::path& file, const EpisodeLogHeader& header)
    : file_(file), partial_(std::filesystem::path(file) += ".partial"), header_(header), deflater_(std::make_unique<Deflater>()) {
  if (!(header_.frame_rate_hz > 0.0) || header_.frame_rate_hz > 240.0) {
    throw InputError("episode log frame rate " + std::to_string(header_.frame_rate_hz) + ": must be in (0, 240] frames per second");
  }
  out_.open(partial_, std::ios::binary | std::ios::trunc);
  if (!out_) throw InputError("cannot write episode log '" + partial_.string() + "'");
  out_.write(kMagic.data(), kMagic.size());
  out_.write(reinterpret_cast<const char*>(&kEpisodeLogVersion), sizeof kEpisodeLogVersion);
  compressed_bytes_ = kMagic.size() + sizeof kEpisodeLogVersion;
  ByteWriter w(pending_);
  EncodeHeader(w, header_);
  Emit(false);
}

EpisodeLogWriter::~EpisodeLogWriter() {
  if (finished_) return;
  out_.close();
  std::error_code error;
  std::filesystem::remove(partial_, error);
}

void EpisodeLogWriter::Consume(const FrameState& frame) {
  const Stopwatch timer;
  if (frame.voxels != nullptr && frame.voxels->resolution_m != header_.voxel_resolution_m) {
    throw std::logic_error("EpisodeLogWriter: the voxels' resolution differs from the header's");
  }
  ByteWriter w(pending_);
  EncodeFrame(w, previous_, frame);
  Emit(false);
  previous_ = frame;
  ++frames_;
  write_s_ += timer.ElapsedSeconds();
}

void EpisodeLogWriter::Emit(bool finish) {
  raw_bytes_ += pending_.size();
  z_stream& z = deflater_->z;
  z.next_in = reinterpret_cast<Bytef*>(pending_.data());
  z.avail_in = static_cast<uInt>(pending_.size());
  int rc = Z_OK;
  do {
    z.next_out = deflater_->out.data();
    z.avail_out = static_cast<uInt>(deflater_->out.size());
    rc = deflate(&z, finish ? Z_FINISH : Z_NO_FLUSH);
    if (rc == Z_STREAM_ERROR) throw std::runtime_error("zlib: deflate failed");
    const std::size_t produced = deflater_->out.size() - z.avail_out;
    out_.write(reinterpret_cast<const char*>(deflater_->out.data()), static_cast<std::streamsize>(produced));
    compressed_bytes_ += produced;
  } while (z.avail_out == 0 || (finish && rc != Z_STREAM_END));
  pending_.clear();
  if (!out_) throw InputError("failed writing episode log '" + partial_.string() + "' (disk full?)");
}

void EpisodeLogWriter::Finish() {
  if (finished_) return;
  ByteWriter w(pending_);
  w.U8(kEndRecord);
  w.Varint(static_cast<std::uint64_t>(frames_));
  Emit(true);
  out_.close();
  if (!out_) throw InputError("failed writing episode log '" + partial_.string() + "'");
  std::error_code error;
  std::filesystem::rename(partial_, file_, error);
  if (error) throw InputError("cannot move '" + partial_.string() + "' to '" + file_.string() + "': " + error.message());
  finished_ = true;
}

// ---- Reader ------------------------------------------------------------------------------------

struct EpisodeLogReader::Decoder {
  Inflater in;
  ByteReader r{in};
  EpisodeLogHeader header;
  FrameState previous;
  std::shared_ptr<std::vector<Eigen::Vector3f>> trail = std::make_shared<std::vector<Eigen::Vector3f>>();
  std::shared_ptr<const VoxelSet> voxels;
  std::int64_t frames = 0;

  explicit Decoder(const std::filesystem::path& file) : in(file) {
    header = DecodeHeader(r);
    voxels = std::make_shared<const VoxelSet>(VoxelSet{header.voxel_resolution_m, {}});
  }

  bool Next(FrameState* out) {
    const std::uint8_t tag = r.U8();
    if (tag == kEndRecord) {
      const std::uint64_t count = r.Varint();
      if (count != static_cast<std::uint64_t>(frames)) {
        throw LogFormatError("is corrupt: the end record counts " + std::to_string(count) + " frames, the log holds " + std::to_string(frames));
      }
      in.ExpectEnd();
      return false;
    }
    if (tag != kFrameRecord) throw LogFormatError("is corrupt: unknown record type " + std::to_string(tag));
    FrameState f = previous;
    f.time_s = r.F64();
    f.goal_index = static_cast<std::uint32_t>(r.Varint());
    if (f.goal_index > header.goals.size()) throw LogFormatError("is corrupt: goal index " + std::to_string(f.goal_index));
    f.travel_distance_m = r.F64();
    f.planner_ms = r.F64();
    const std::uint8_t stage = r.U8();
    if (stage > static_cast<std::uint8_t>(planner::Stage::kDirectToGoal)) throw LogFormatError("is corrupt: stage " + std::to_string(stage));
    f.stage = static_cast<planner::Stage>(stage);
    f.graph_node_count = static_cast<std::uint32_t>(r.Varint());
    f.chassis = r.Pose();
    for (RigidPose& wheel : f.wheels) wheel = r.Pose();

    f.lidar_origin_world = r.Vec3f();
    GetLidar(r, f.lidar_returns);
    GetPointsByReference(r, f.local_frontiers);
    GetPointsByReference(r, f.global_frontiers);
    GetPointsByReference(r, f.tree_nodes);
    GetList(r, f.tree_parents, [](ByteReader& in_bytes, std::vector<std::int32_t>& list) {
      list.push_back(static_cast<std::int32_t>(static_cast<std::int64_t>(list.size()) - in_bytes.Zigzag()));
    });
    GetList(r, f.graph_nodes, [](ByteReader& in_bytes, std::vector<Eigen::Vector3f>& list) { list.push_back(in_bytes.Vec3f()); });
    GetList(r, f.graph_edges, [](ByteReader& in_bytes, std::vector<std::pair<std::int32_t, std::int32_t>>& list) {
      const std::int64_t a = (list.empty() ? 0 : list.back().first) + in_bytes.Zigzag();
      const std::int64_t b = a + in_bytes.Zigzag();
      list.emplace_back(static_cast<std::int32_t>(a), static_cast<std::int32_t>(b));
    });
    GetList(r, f.path, [](ByteReader& in_bytes, std::vector<Eigen::Vector2f>& list) {
      const float x = in_bytes.F32();
      list.emplace_back(x, in_bytes.F32());
    });

    const std::uint64_t trail_added = r.Count();
    for (std::uint64_t i = 0; i < trail_added; ++i) trail->push_back(r.Vec3f());
    f.trail = trail;
    f.trail_size = trail->size();

    const std::vector<std::uint64_t> removed = GetSortedKeys(r);
    const std::vector<std::uint64_t> added = GetSortedKeys(r);
    if (!removed.empty() || !added.empty()) {
      const std::vector<std::uint64_t>& before = voxels->keys;
      if (!std::includes(before.begin(), before.end(), removed.begin(), removed.end())) {
        throw LogFormatError("is corrupt: removes voxels it never added");
      }
      std::vector<std::uint64_t> kept, now;
      std::set_difference(before.begin(), before.end(), removed.begin(), removed.end(), std::back_inserter(kept));
      std::set_union(kept.begin(), kept.end(), added.begin(), added.end(), std::back_inserter(now));
      voxels = std::make_shared<const VoxelSet>(VoxelSet{header.voxel_resolution_m, std::move(now)});
    }
    f.voxels = voxels;
    previous = f;
    ++frames;
    *out = std::move(f);
    return true;
  }
};

EpisodeLogReader::EpisodeLogReader(const std::filesystem::path& file) : file_(file) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    throw InputError("episode log '" + file.string() + "' does not exist (fpas run --out DIR records it unless --no-record)");
  }
  std::int64_t frames_read = 0;
  try {
    // One full pass to check the whole file, so rendering never stops half-way on a bad byte.
    Decoder check(file);
    FrameState frame;
    while (check.Next(&frame)) ++frames_read;
    header_ = check.header;
    frame_count_ = frames_read;
    decoder_ = std::make_unique<Decoder>(file);
  } catch (const LogFormatError& e) {
    throw InputError("episode log '" + file.string() + "' " + e.what() + " (after " + std::to_string(frames_read) + " frames)");
  }
}

EpisodeLogReader::~EpisodeLogReader() = default;

bool EpisodeLogReader::Next(FrameState* frame) {
  try {
    return decoder_->Next(frame);
  } catch (const LogFormatError& e) {  // the file changed since it was checked
    throw InputError("episode log '" + file_.string() + "' " + e.what());
  }
}

}  // namespace fpas::app
