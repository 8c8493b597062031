// The episode log on hand-made frames: every field round-trips bit-exact, a log of format
// version 1 written before is read and written again byte for byte, and a truncated, corrupt,
// hostile, foreign, future-version or missing log is an InputError naming the file.

#include <gtest/gtest.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <cstring>
#include <iterator>
#include <limits>
#include <string>

#include "fpas/app/film/episode_log.h"
#include "fpas/common/error.h"
#include "fpas/common/rng.h"
#include "fpas/worlds/registry.h"
#include "fpas/worlds/world_fingerprint.h"

namespace fpas::app {
namespace {

std::filesystem::path TempFile(const std::string& name) { return std::filesystem::temp_directory_path() / name; }

EpisodeLogHeader SmallHeader() {
  EpisodeLogHeader h;
  h.world.world = "flat";
  h.world.world_seed = 7;
  h.world.mesh_dirs = {"/a", "/b"};
  h.world_fingerprint = worlds::WorldFingerprint(worlds::MakeFlatWorld());
  h.goals = {Vec2(5, 1), Vec2(-3, 2)};
  h.planner = "fpas-fixed";
  h.seed = 3;
  h.vehicle.body_length_m = 0.9;
  h.voxel_resolution_m = 0.3;
  h.frame_rate_hz = 10.0;
  return h;
}

/// Frames that change the way a run does: the vehicle moves every frame, the scan and the planner
/// every third, the map sometimes, the trail grows.
std::vector<FrameState> SyntheticFrames(int count) {
  Rng rng(42);
  std::vector<FrameState> frames;
  auto trail = std::make_shared<std::vector<Eigen::Vector3f>>();
  auto voxels = std::make_shared<const VoxelSet>(VoxelSet{0.3, {}});
  FrameState f;
  for (int i = 0; i < count; ++i) {
    f.time_s = 0.1 * i;
    f.goal_index = static_cast<std::uint32_t>(std::min(i / 16, 2));  // 2 goals: 0, 1, then 2 = all reached
    f.travel_distance_m = 0.2 * i;
    f.planner_ms = 1.0 + rng.Uniform(0.0, 1.0);
    f.stage = i % 5 == 0 ? planner::Stage::kReplanning : planner::Stage::kReactive;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.rotate(Eigen::AngleAxisd(0.05 * i, Vec3::UnitZ()));
    T.translation() = Vec3(0.2 * i, 0.01 * i, 0.2);
    f.chassis = RigidPose::From(T);
    for (std::size_t w = 0; w < 4; ++w) {
      T.translate(Vec3(0.1, 0.2, 0.0));
      f.wheels[w] = RigidPose::From(T);
    }
    if (i % 3 == 0) {
      f.lidar_origin_world = Eigen::Vector3f(0.2f * i, 0.0f, 0.75f);
      f.lidar_returns.clear();
      for (int k = 0; k < 300; ++k) {
        const double a = 2 * kPi * k / 300.0;
        f.lidar_returns.push_back({static_cast<std::int16_t>(500 * std::cos(a) + rng.Uniform(-3, 3)),
                                   static_cast<std::int16_t>(500 * std::sin(a)), static_cast<std::int16_t>(k % 7 == 0 ? -75 : 40)});
      }
      f.local_frontiers.clear();
      for (int k = 0; k < 20 + i; ++k) f.local_frontiers.emplace_back(rng.Uniform(-10, 10), rng.Uniform(-10, 10), 0.0f);
      std::reverse(f.global_frontiers.begin(), f.global_frontiers.end());  // the same points, re-ordered
      f.global_frontiers.emplace_back(static_cast<float>(i), 1.0f, 0.0f);
      f.tree_nodes.clear();
      f.tree_parents.clear();
      for (int k = 0; k < 50; ++k) {
        f.tree_nodes.emplace_back(rng.Uniform(-5, 5), rng.Uniform(-5, 5), 0.0f);
        f.tree_parents.push_back(k == 0 ? -1 : static_cast<std::int32_t>(rng.UniformInt(0, k - 1)));
      }
      f.graph_nodes.emplace_back(static_cast<float>(i), 2.0f, 0.0f);
      if (f.graph_nodes.size() > 1) f.graph_edges.emplace_back(static_cast<std::int32_t>(f.graph_nodes.size() - 2), static_cast<std::int32_t>(f.graph_nodes.size() - 1));
      f.path = {Eigen::Vector2f(0.2f * i, 0.0f), Eigen::Vector2f(0.2f * i + 3.0f, 1.0f)};
    }
    if (i % 4 == 1) {
      VoxelSet next = *voxels;
      if (!next.keys.empty() && i % 8 == 1) next.keys.erase(next.keys.begin());  // a voxel freed
      for (int k = 0; k < 5; ++k) next.keys.push_back(PackVoxelKey(static_cast<std::uint16_t>(32768 + i), static_cast<std::uint16_t>(32768 + k), 32770));
      std::sort(next.keys.begin(), next.keys.end());
      voxels = std::make_shared<const VoxelSet>(std::move(next));
    }
    f.voxels = voxels;
    for (int k = 0; k < 5; ++k) trail->emplace_back(0.04f * (5 * i + k), 0.0f, 0.2f);
    f.trail = trail;
    f.trail_size = trail->size();
    frames.push_back(f);
  }
  return frames;
}

std::filesystem::path WriteLog(const std::string& name, const std::vector<FrameState>& frames) {
  const std::filesystem::path file = TempFile(name);
  std::filesystem::remove(file);
  EpisodeLogWriter writer(file, SmallHeader());
  for (const FrameState& f : frames) writer.Consume(f);
  EXPECT_FALSE(std::filesystem::exists(file));  // only FILE.partial until Finish
  writer.Finish();
  return file;
}

std::string ReadBytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void WriteBytes(const std::filesystem::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << bytes;
}

/// The InputError's message, or "" when none was thrown.
std::string OpenError(const std::filesystem::path& file) {
  try {
    EpisodeLogReader reader(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(EpisodeLog, EveryFrameRoundTripsBitExact) {
  const std::vector<FrameState> frames = SyntheticFrames(40);
  const std::filesystem::path file = WriteLog("fpas_log_roundtrip.fpaslog", frames);
  EpisodeLogReader reader(file);
  const EpisodeLogHeader& h = reader.header();
  EXPECT_EQ(h.world.world, "flat");
  EXPECT_EQ(h.world.world_seed, 7u);
  EXPECT_EQ(h.world.mesh_dirs, (std::vector<std::string>{"/a", "/b"}));
  EXPECT_EQ(h.world_fingerprint, worlds::WorldFingerprint(worlds::MakeFlatWorld()));
  ASSERT_EQ(h.goals.size(), 2u);
  EXPECT_EQ(h.goals[1], Vec2(-3, 2));
  EXPECT_EQ(h.planner, "fpas-fixed");
  EXPECT_EQ(h.vehicle.body_length_m, 0.9);
  EXPECT_EQ(h.frame_rate_hz, 10.0);
  EXPECT_EQ(reader.frame_count(), 40);
  FrameState f;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    ASSERT_TRUE(reader.Next(&f));
    EXPECT_TRUE(SameFrame(f, frames[i])) << "frame " << i;
  }
  EXPECT_FALSE(reader.Next(&f));
}

TEST(EpisodeLog, AnAbandonedLogLeavesNoFile) {
  const std::filesystem::path file = TempFile("fpas_log_abandoned.fpaslog");
  std::filesystem::remove(file);
  {
    EpisodeLogWriter writer(file, SmallHeader());
    for (const FrameState& f : SyntheticFrames(3)) writer.Consume(f);
  }  // destroyed without Finish (as when a run throws)
  EXPECT_FALSE(std::filesystem::exists(file));
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(file) += ".partial"));
}

TEST(EpisodeLog, UnwritablePathIsAnInputError) {
  EXPECT_THROW(EpisodeLogWriter("/proc/fpas/none.fpaslog", SmallHeader()), InputError);
}

TEST(EpisodeLog, TruncatedLogIsAnInputErrorNamingTheFile) {
  const std::filesystem::path file = WriteLog("fpas_log_truncated.fpaslog", SyntheticFrames(40));
  const std::string bytes = ReadBytes(file);
  for (std::size_t keep : {std::size_t{5}, std::size_t{14}, bytes.size() / 2, bytes.size() - 3}) {
    WriteBytes(file, bytes.substr(0, keep));
    const std::string error = OpenError(file);
    EXPECT_NE(error.find(file.string()), std::string::npos) << "kept " << keep << " bytes: '" << error << "'";
    EXPECT_TRUE(error.find("truncated") != std::string::npos || error.find("corrupt") != std::string::npos) << error;
  }
}

TEST(EpisodeLog, CorruptLogIsAnInputErrorNamingTheFile) {
  const std::filesystem::path file = WriteLog("fpas_log_corrupt.fpaslog", SyntheticFrames(40));
  const std::string bytes = ReadBytes(file);
  // A flipped byte anywhere in the compressed data: zlib's checksum or its decoder catches it.
  for (std::size_t at : {std::size_t{20}, bytes.size() / 3, bytes.size() / 2, bytes.size() - 2}) {
    std::string damaged = bytes;
    damaged[at] = static_cast<char>(damaged[at] ^ 0x5a);
    WriteBytes(file, damaged);
    const std::string error = OpenError(file);
    EXPECT_NE(error.find(file.string()), std::string::npos) << "byte " << at << ": '" << error << "'";
  }
  WriteBytes(file, bytes + "extra");
  EXPECT_NE(OpenError(file).find("corrupt"), std::string::npos);
}

TEST(EpisodeLog, ForeignFileFutureVersionAndMissingFileAreInputErrors) {
  const std::filesystem::path file = TempFile("fpas_log_foreign.fpaslog");
  WriteBytes(file, "hello, this is not a log at all");
  EXPECT_NE(OpenError(file).find("is not an fpas episode log"), std::string::npos);
  std::string bytes = ReadBytes(WriteLog("fpas_log_version.fpaslog", SyntheticFrames(2)));
  bytes[8] = 9;  // version 9
  WriteBytes(file, bytes);
  EXPECT_NE(OpenError(file).find("version 9"), std::string::npos);
  const std::filesystem::path missing = TempFile("fpas_log_missing_dir") / "episode.fpaslog";
  EXPECT_NE(OpenError(missing).find(missing.string() + "' does not exist"), std::string::npos);
}

TEST(EpisodeLog, FingerprintTellsWorldsApart) {
  const worlds::WorldSpec a = worlds::MakeBuiltinWorld("forest-small", 1);
  EXPECT_EQ(worlds::WorldFingerprint(a), worlds::WorldFingerprint(worlds::MakeBuiltinWorld("forest-small", 1)));
  EXPECT_NE(worlds::WorldFingerprint(a), worlds::WorldFingerprint(worlds::MakeBuiltinWorld("forest-small", 2)));
  worlds::WorldSpec moved = a;
  moved.cylinders.front().center_m.x() += 0.01;
  EXPECT_NE(worlds::WorldFingerprint(a), worlds::WorldFingerprint(moved));
}

// ---- Format stability and hostile input ---------------------------------------------------------

/// The decompressed records of a log file's bytes (after the 12-byte prefix).
std::string Records(const std::string& file_bytes) {
  z_stream z{};
  EXPECT_EQ(inflateInit(&z), Z_OK);
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(file_bytes.data() + 12));
  z.avail_in = static_cast<uInt>(file_bytes.size() - 12);
  std::string out;
  char buffer[1 << 16];
  int rc = Z_OK;
  while (rc == Z_OK) {
    z.next_out = reinterpret_cast<Bytef*>(buffer);
    z.avail_out = sizeof buffer;
    rc = inflate(&z, Z_NO_FLUSH);
    out.append(buffer, sizeof buffer - z.avail_out);
  }
  EXPECT_EQ(rc, Z_STREAM_END);
  inflateEnd(&z);
  return out;
}

/// A log file holding `records`, with the prefix of `file_bytes`.
std::string WithRecords(const std::string& file_bytes, const std::string& records) {
  uLongf size = compressBound(static_cast<uLong>(records.size()));
  std::string compressed(size, '\0');
  EXPECT_EQ(compress2(reinterpret_cast<Bytef*>(compressed.data()), &size, reinterpret_cast<const Bytef*>(records.data()),
                      static_cast<uLong>(records.size()), 3),
            Z_OK);
  return file_bytes.substr(0, 12) + compressed.substr(0, size);
}

std::string Varint(std::uint64_t v) {
  std::string out;
  for (; v >= 0x80; v >>= 7) out.push_back(static_cast<char>((v & 0x7f) | 0x80));
  out.push_back(static_cast<char>(v));
  return out;
}

/// Bytes of the header record of SmallHeader() (a log without frames ends in 'E', varint 0).
std::size_t HeaderRecordBytes() {
  const std::string records = Records(ReadBytes(WriteLog("fpas_log_empty.fpaslog", {})));
  EXPECT_EQ(records.substr(records.size() - 2), std::string("E\0", 2));
  return records.size() - 2;
}

TEST(EpisodeLog, AVersion1LogFromBeforeIsReadAndWrittenAgainByteForByte) {
  // tests/fixtures/episode_log/synthetic-v1.fpaslog: SyntheticFrames(40) under SmallHeader(),
  // written by the episode log before its codec, stream and format were split.
  const std::filesystem::path fixture = std::filesystem::path(FPAS_SOURCE_DIR) / "tests/fixtures/episode_log/synthetic-v1.fpaslog";
  EpisodeLogReader reader(fixture);
  EXPECT_EQ(reader.frame_count(), 40);
  const std::filesystem::path again = TempFile("fpas_log_again.fpaslog");
  std::filesystem::remove(again);
  EpisodeLogWriter writer(again, reader.header());
  FrameState f;
  while (reader.Next(&f)) writer.Consume(f);
  writer.Finish();
  EXPECT_TRUE(ReadBytes(again) == ReadBytes(fixture));
}

TEST(EpisodeLog, AFrameTimeFarAheadOfTheFrameRateIsRefused) {
  // Was: `fpas render` filmed the gap up to 1e300 s, frame by frame (no answer, v.mp4.partial left).
  const std::string bytes = ReadBytes(WriteLog("fpas_log_time.fpaslog", SyntheticFrames(3)));
  const std::size_t frame = HeaderRecordBytes();
  std::string records = Records(bytes);
  ASSERT_EQ(records[frame], 'F');
  for (double t : {1e300, std::numeric_limits<double>::quiet_NaN(), -1.0, 3.0}) {
    std::memcpy(&records[frame + 1], &t, sizeof t);
    const std::filesystem::path file = TempFile("fpas_log_time.fpaslog");
    WriteBytes(file, WithRecords(bytes, records));
    const std::string error = OpenError(file);
    EXPECT_NE(error.find(file.string()), std::string::npos) << t << ": '" << error << "'";
    EXPECT_NE(error.find("frame 0 at time"), std::string::npos) << t << ": '" << error << "'";
  }
  // Frame 1 before frame 0.
  std::string backwards = Records(bytes);
  const double late = 0.15;
  std::memcpy(&backwards[frame + 1], &late, sizeof late);
  WriteBytes(TempFile("fpas_log_time.fpaslog"), WithRecords(bytes, backwards));
  EXPECT_NE(OpenError(TempFile("fpas_log_time.fpaslog")).find("frame 1 at time"), std::string::npos);
}

TEST(EpisodeLog, TheWriterRefusesAFrameTheReaderWould) {
  const std::filesystem::path file = TempFile("fpas_log_refused.fpaslog");
  EpisodeLogWriter writer(file, SmallHeader());
  FrameState f = SyntheticFrames(1).front();
  f.time_s = 1e300;
  EXPECT_THROW(writer.Consume(f), std::logic_error);
  EpisodeLogHeader fast = SmallHeader();
  fast.frame_rate_hz = 1e6;
  EXPECT_THROW(EpisodeLogWriter(file, fast), InputError);
}

TEST(EpisodeLog, ACountClaiming2To60EntriesIsRefusedBeforeAllocating) {
  const std::string bytes = ReadBytes(WriteLog("fpas_log_count.fpaslog", SyntheticFrames(3)));
  const std::string records = Records(bytes);
  const std::uint64_t huge = std::uint64_t{1} << 60;
  // The header's first field, the world name "flat": its length.
  ASSERT_EQ(records.substr(1, 5), Varint(4) + "flat");
  const std::filesystem::path file = TempFile("fpas_log_count.fpaslog");
  WriteBytes(file, WithRecords(bytes, records.substr(0, 1) + Varint(huge) + records.substr(2)));
  std::string error = OpenError(file);
  EXPECT_NE(error.find(file.string()), std::string::npos) << error;
  EXPECT_NE(error.find("entries"), std::string::npos) << error;
  // Frame 0's scan (300 returns, stored as 301) after its tag, time, goal, distance, planner
  // time, stage, node count, five poses and the scan's origin.
  const std::size_t scan = HeaderRecordBytes() + 1 + 8 + 1 + 8 + 8 + 1 + 1 + 5 * 28 + 12;
  ASSERT_EQ(records.substr(scan, 2), Varint(301));
  for (std::uint64_t claim : {huge + 1, (std::uint64_t{1} << 24) + 2, std::uint64_t{1} << 23}) {
    WriteBytes(file, WithRecords(bytes, records.substr(0, scan) + Varint(claim) + records.substr(scan + 2)));
    error = OpenError(file);
    EXPECT_NE(error.find("a scan of"), std::string::npos) << claim << ": " << error;
  }
}

}  // namespace
}  // namespace fpas::app
