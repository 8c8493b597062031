// Planner episodes on the real Bullet vehicle ("planner against physics drift"), in small worlds.

#include <gtest/gtest.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "../support/test_worlds.h"
#include "fpas/app/harness/episode.h"
#include "fpas/app/records/metrics.h"
#include "fpas/app/film/episode_log.h"
#include "fpas/app/film/episode_video.h"
#include "fpas/app/film/frame_renderer.h"
#include "fpas/app/film/frame_state.h"
#include "fpas/common/error.h"
#include "fpas/worlds/registry.h"
#include "fpas/worlds/world_fingerprint.h"

namespace fpas::app {
namespace {

using testing::WallWorld;

EpisodeOptions ShortEpisode() {
  EpisodeOptions o;
  o.max_sim_time_s = 90.0;
  return o;
}

TEST(Episode, GoesAroundAWallToTheGoalWithoutCollision) {
  const EpisodeResult r = RunEpisode(WallWorld(), ShortEpisode(), {22.0});
  ASSERT_EQ(r.goals.size(), 1u);
  EXPECT_TRUE(r.success) << r.end_reason;
  EXPECT_EQ(r.collisions, 0);
  EXPECT_GT(r.goals[0].travel_distance_m, 20.0);  // the wall forces a detour
  EXPECT_LT(r.goals[0].travel_distance_m, 2.0 * 22.0);
  EXPECT_GT(r.goals[0].planner_cycles, 10);
  EXPECT_EQ(r.goals[0].optimal_distance_m, 22.0);
  // Around the wall's end, the body comes nearer than the 2 m cap but never touches it.
  EXPECT_EQ(r.goals[0].contact_time_s, 0.0);
  EXPECT_GT(r.goals[0].min_clearance_m, 0.05);
  EXPECT_LT(r.goals[0].min_clearance_m, 2.0);
  EXPECT_EQ(r.min_clearance_m, r.goals[0].min_clearance_m) << "one leg: the episode's is the leg's";
}

TEST(Episode, TheDefaultWorldForestSmallReachesAllThreeGoals) {
  // The README's main job, as a test: every goal, no collision (seed 1; see docs/performance.md).
  const worlds::WorldSpec world = worlds::MakeBuiltinWorld("forest-small", 1);
  EpisodeOptions o;
  o.record_trajectory = false;
  const EpisodeResult r = RunEpisode(world, o);
  EXPECT_TRUE(r.success) << r.end_reason;
  EXPECT_EQ(r.collisions, 0);
  ASSERT_EQ(r.goals.size(), 3u);
  for (const GoalMetrics& g : r.goals) EXPECT_TRUE(g.reached) << "goal " << g.index << ": " << ToString(g.status);
  EXPECT_LT(r.travel_distance_m, 1.5 * 88.35);  // the omniscient optimum is 88.35 m
}

TEST(Episode, SameSeedSameMetrics) {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  world.goals = {Vec2(12, 4)};
  EpisodeOptions o = ShortEpisode();
  o.lidar.range_noise_stddev_m = 0.01;
  const EpisodeResult a = RunEpisode(world, o), b = RunEpisode(world, o);
  ASSERT_TRUE(a.success) << a.end_reason;
  EXPECT_EQ(a.travel_distance_m, b.travel_distance_m);
  EXPECT_EQ(a.sim_time_s, b.sim_time_s);
  EXPECT_EQ(a.goals[0].graph_nodes, b.goals[0].graph_nodes);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  EXPECT_EQ(a.trajectory.back().position_m, b.trajectory.back().position_m);
}

TEST(Episode, ReachesTheGoalWithInjectedOdometryDrift) {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  world.goals = {Vec2(15, 5)};
  EpisodeOptions o = ShortEpisode();
  o.drift.scale_error = 0.02;           // 2 % odometry scale error
  o.drift.yaw_drift_rad_per_m = 0.002;  // ~0.1 deg of heading error per metre
  const EpisodeResult r = RunEpisode(world, o);
  ASSERT_TRUE(r.success) << r.end_reason;
  // The planner believes it is within 1 m of the goal; the truth is off by the accumulated drift
  // (~2 % of 16 m plus the heading error's sweep): within 1.5 m.
  EXPECT_LT(r.goals[0].final_distance_to_goal_m, 1.5);
}

TEST(Episode, EndsAsStalledWhenTheVehicleStaysInOnePlace) {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  world.goals = {Vec2(30, 0)};
  EpisodeOptions o = ShortEpisode();
  o.stall_timeout_s = 4.0;
  o.stall_radius_m = 50.0;  // 30 m away, so "staying in one place" for 4 s is certain
  const EpisodeResult r = RunEpisode(world, o);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.goals[0].status, GoalStatus::kStalled);
  EXPECT_NEAR(r.sim_time_s, 4.0, 0.05);
  EXPECT_NE(r.end_reason.find("stalled"), std::string::npos) << r.end_reason;
  o.stall_radius_m = 0.0;
  EXPECT_THROW(RunEpisode(world, o), InputError);
}

TEST(Episode, MetricsJsonCarriesTheDocumentedFields) {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  world.goals = {Vec2(6, 0)};
  const EpisodeResult r = RunEpisode(world, ShortEpisode(), {6.0});
  const nlohmann::json json = nlohmann::json::parse(records::MetricsJson(r));
  for (const char* key : {"world", "planner", "seed", "collisions", "contact_time_s", "min_clearance_m", "success",
                          "wall_time_s", "sim_time_s"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  ASSERT_EQ(json["goals"].size(), 1u);
  for (const char* key : {"reached", "travel_distance_m", "planner_time_ms_mean", "planner_time_ms_median",
                          "map_update_ms_median", "graph_nodes", "sim_time_s", "optimal_distance_m", "contact_time_s",
                          "min_clearance_m"}) {
    EXPECT_TRUE(json["goals"][0].contains(key)) << key;
  }
  EXPECT_EQ(json["goals"][0]["reached"], true);
  EXPECT_EQ(json["world"], "flat");
  // planner_trace.csv: one row per planning cycle, the last one the goal reached.
  ASSERT_EQ(static_cast<int>(r.plan_trace.size()), r.goals[0].planner_cycles);
  EXPECT_EQ(r.plan_trace.back().status, planner::PlanStatus::kGoalReached);
  EXPECT_EQ(r.plan_trace.front().goal_index, 1);
  const std::string csv = records::PlanTraceCsv(r.plan_trace);
  EXPECT_EQ(csv.rfind("t,goal,x,y,yaw,status,stage,reused_previous_path,", 0), 0u);
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), r.plan_trace.size() + 1);
  EXPECT_NE(csv.find(",recoveries,layer_ms,cost_to_go_ms,frontier_ms,tree_ms,gain_ms,graph_ms\n"), std::string::npos);
  // The phases are timed inside Plan, so together they never exceed it.
  double tree_ms = 0.0;
  for (const PlanCycleRecord& c : r.plan_trace) {
    const planner::PlanPhaseTimes& p = c.phase_ms;
    EXPECT_LE(p.layer + p.cost_to_go + p.frontier + p.tree + p.gain + p.graph, c.plan_ms + 1e-6);
    tree_ms += p.tree;
  }
  EXPECT_GT(tree_ms, 0.0);  // FPAS grows its tree every cycle
}

TEST(Episode, RejectsAWorldWithoutGoalsAndAnUnknownPlanner) {
  EXPECT_THROW(RunEpisode(worlds::MakeFlatWorld(), ShortEpisode()), InputError);
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  world.goals = {Vec2(5, 0)};
  EpisodeOptions o = ShortEpisode();
  o.planner = "astar-magic";
  EXPECT_THROW(RunEpisode(world, o), InputError);
}

}  // namespace
}  // namespace fpas::app

namespace fpas::app {
namespace {

TEST(EpisodeVideo, FilmingDoesNotChangeTheRunAndWritesTheClip) {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  world.goals = {Vec2(6, 2)};
  EpisodeOptions o;
  o.max_sim_time_s = 60.0;
  const EpisodeResult plain = RunEpisode(world, o);
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "fpas_episode_video_test.mp4";
  std::filesystem::remove(file);
  EpisodeVideo video(world, VehicleShape::Of(o.vehicle), {file, 5, 96, 64, CameraMode::kTop});
  FrameCapture capture({&video});
  const EpisodeResult filmed = RunEpisode(world, o, {}, &capture);
  video.Finish();
  ASSERT_TRUE(plain.success) << plain.end_reason;
  EXPECT_EQ(plain.travel_distance_m, filmed.travel_distance_m);
  EXPECT_EQ(plain.sim_time_s, filmed.sim_time_s);
  EXPECT_EQ(plain.goals[0].graph_nodes, filmed.goals[0].graph_nodes);
  const render::VideoInfo info = render::ProbeVideo(file);
  EXPECT_EQ(info.width, 96);
  EXPECT_EQ(info.height, 64);
  EXPECT_NEAR(info.frames, filmed.sim_time_s * 5.0, 1.5);  // one frame per 0.2 s of sim time
}

TEST(EpisodeVideo, BadSettingsAreInputErrors) {
  int w = 0, h = 0;
  EXPECT_THROW(ParseResolution("1281x720", &w, &h), InputError);
  EXPECT_THROW(ParseResolution("big", &w, &h), InputError);
  ParseResolution("1280x720", &w, &h);
  EXPECT_EQ(w, 1280);
  EXPECT_EQ(h, 720);
  EXPECT_THROW(ParseCameraMode("drone"), InputError);
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  EXPECT_THROW(EpisodeVideo(world, VehicleShape{}, {"/tmp/clip.avi", 30, 64, 48, CameraMode::kChase}), InputError);
  EXPECT_THROW(EpisodeVideo(world, VehicleShape{}, {"/proc/none/clip.mp4", 30, 64, 48, CameraMode::kChase}), InputError);
  EXPECT_THROW(EpisodeVideo(world, VehicleShape{}, {"/tmp/clip.mp4", 0, 64, 48, CameraMode::kChase}), InputError);
}

}  // namespace
}  // namespace fpas::app

namespace fpas::app {
namespace {

/// A wall and a tree between the start and the goal: the map gets occupied voxels to track.
worlds::WorldSpec ObstacleWorld() {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  world.name = "obstacles";
  testing::AddBox(world, Vec3(6, -3, 0), Vec3(6.4, 3, 2.0), "wall");
  testing::AddCylinder(world, Vec2(3, 3), 0.3, 3.0, "tree");
  world.goals = {Vec2(12, 1)};
  return world;
}

EpisodeLogHeader HeaderFor(const worlds::WorldSpec& world, const EpisodeOptions& o, double fps) {
  EpisodeLogHeader h;
  h.world.world = world.name;
  h.world_fingerprint = worlds::WorldFingerprint(world);
  h.goals = world.goals;
  h.planner = o.planner;
  h.vehicle = VehicleShape::Of(o.vehicle);
  h.voxel_resolution_m = o.planner_options.shared.map.resolution_m;
  h.frame_rate_hz = fps;
  return h;
}

/// Keeps every frame it is handed (the "live" side of the comparisons).
class FrameKeeper final : public FrameSink {
 public:
  explicit FrameKeeper(double rate_hz) : rate_hz_(rate_hz) {}
  double frame_rate_hz() const override { return rate_hz_; }
  void Consume(const FrameState& frame) override { frames.push_back(frame); }
  std::vector<FrameState> frames;

 private:
  double rate_hz_;
};

/// The deterministic part of a run's metrics (wall-clock timings left out).
void ExpectSameRun(const EpisodeResult& a, const EpisodeResult& b) {
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.end_reason, b.end_reason);
  EXPECT_EQ(a.travel_distance_m, b.travel_distance_m);
  EXPECT_EQ(a.sim_time_s, b.sim_time_s);
  EXPECT_EQ(a.collisions, b.collisions);
  ASSERT_EQ(a.goals.size(), b.goals.size());
  for (std::size_t g = 0; g < a.goals.size(); ++g) {
    EXPECT_EQ(a.goals[g].status, b.goals[g].status);
    EXPECT_EQ(a.goals[g].planner_cycles, b.goals[g].planner_cycles);
    EXPECT_EQ(a.goals[g].replanning_cycles, b.goals[g].replanning_cycles);
    EXPECT_EQ(a.goals[g].graph_nodes, b.goals[g].graph_nodes);
    EXPECT_EQ(a.goals[g].final_distance_to_goal_m, b.goals[g].final_distance_to_goal_m);
  }
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) ASSERT_EQ(a.trajectory[i].position_m, b.trajectory[i].position_m) << i;
  EXPECT_EQ(a.final_graph_nodes, b.final_graph_nodes);
}

TEST(EpisodeLog, RecordingDoesNotChangeTheRun) {
  const worlds::WorldSpec world = ObstacleWorld();
  EpisodeOptions o;
  o.max_sim_time_s = 60.0;
  const EpisodeResult plain = RunEpisode(world, o);
  ASSERT_TRUE(plain.success) << plain.end_reason;
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "fpas_recording_test.fpaslog";
  EpisodeLogWriter log(file, HeaderFor(world, o, 30.0));
  FrameCapture capture({&log});
  const EpisodeResult recorded = RunEpisode(world, o, {}, &capture);
  log.Finish();
  ExpectSameRun(plain, recorded);
  EXPECT_NEAR(static_cast<double>(log.frames()), recorded.sim_time_s * 30.0, 1.5);
  EXPECT_EQ(EpisodeLogReader(file).frame_count(), log.frames());
}

/// Checks the incremental voxel tracker against a walk of the whole OcTree at every frame.
class VoxelChecker final : public EpisodeObserver {
 public:
  double frame_rate_hz() const override { return rate_hz_; }
  void OnFrame(const EpisodeView& view) override {
    const FrameState frame = builder_.Capture(view);
    ASSERT_NE(frame.voxels, nullptr);
    EXPECT_EQ(frame.voxels->keys, OccupiedVoxelsAboveGround(view.planner.Map(), view.world.terrain)) << "at t = " << view.time_s;
    max_voxels = std::max(max_voxels, frame.voxels->keys.size());
    std::vector<std::uint64_t> gone;
    std::set_difference(previous_.begin(), previous_.end(), frame.voxels->keys.begin(), frame.voxels->keys.end(), std::back_inserter(gone));
    freed += gone.size();
    previous_ = frame.voxels->keys;
    ++frames;
  }
  double rate_hz_ = 10.0;
  std::size_t max_voxels = 0;
  std::size_t freed = 0;  ///< voxels that were occupied and no longer are
  int frames = 0;

 private:
  FrameStateBuilder builder_;
  std::vector<std::uint64_t> previous_;
};

TEST(FrameState, TheIncrementalVoxelSetEqualsTheWholeMapAtEveryFrame) {
  const worlds::WorldSpec world = ObstacleWorld();
  EpisodeOptions o;
  o.max_sim_time_s = 60.0;
  o.lidar.range_noise_stddev_m = 0.02;  // noisy returns flip voxels both ways
  VoxelChecker at_scan_rate;  // one frame per scan: the incremental path
  RunEpisode(world, o, {}, &at_scan_rate);
  EXPECT_GT(at_scan_rate.max_voxels, 100u);  // the wall and the tree are in the map
  EXPECT_GT(at_scan_rate.frames, 50);
  EXPECT_GT(at_scan_rate.freed, 0u);  // the removal path ran too
  VoxelChecker slower;  // frames rarer than scans: the full-walk fallback
  slower.rate_hz_ = 3.0;
  RunEpisode(world, o, {}, &slower);
  EXPECT_GT(slower.frames, 15);
}

TEST(EpisodeLog, AFrameDrawnFromTheLogIsTheFrameDrawnLive) {
  const worlds::WorldSpec world = ObstacleWorld();
  EpisodeOptions o;
  o.max_sim_time_s = 60.0;
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "fpas_live_vs_log_test.fpaslog";
  EpisodeLogWriter log(file, HeaderFor(world, o, 10.0));
  FrameKeeper live(10.0);
  FrameCapture capture({&log, &live});
  const EpisodeResult r = RunEpisode(world, o, {}, &capture);
  log.Finish();
  ASSERT_TRUE(r.success) << r.end_reason;

  EpisodeLogReader reader(file);
  ASSERT_EQ(reader.frame_count(), static_cast<std::int64_t>(live.frames.size()));
  const FrameRenderSettings settings{CameraMode::kChase, 160, 96, 10.0};
  FrameRenderer live_renderer(world, VehicleShape::Of(o.vehicle), settings);
  FrameRenderer log_renderer(world, reader.header().vehicle, settings);
  FrameState logged;
  int compared = 0;
  for (std::size_t i = 0; i < live.frames.size(); ++i) {
    ASSERT_TRUE(reader.Next(&logged));
    ASSERT_TRUE(SameFrame(logged, live.frames[i])) << "frame " << i;
    const render::Image a = live_renderer.Render(live.frames[i]);
    const render::Image& b = log_renderer.Render(logged);
    if (i % 10 == 0 || i + 1 == live.frames.size()) {
      EXPECT_EQ(a.bgra, b.bgra) << "frame " << i << " differs";
      ++compared;
    }
  }
  EXPECT_GT(compared, 5);
  // Something of the run is in the picture: the frame is not the background alone.
  const render::Image last = live_renderer.Render(live.frames.back());
  int distinct = 0;
  for (int y = 0; y < last.height; y += 4) distinct += last.RgbAt(80, y) != last.RgbAt(80, 0);
  EXPECT_GT(distinct, 3);
}

TEST(FrameRenderer, CamerasAboveCutAwayCeilingsSoTheVehicleShows) {
  worlds::WorldSpec world = ObstacleWorld();
  testing::AddBox(world, Vec3(-20, -20, 2.8), Vec3(20, 20, 3.1), "ceiling");  // a roof over everything
  EpisodeOptions o;
  o.max_sim_time_s = 2.0;
  FrameKeeper live(5.0);
  FrameCapture capture({&live});
  RunEpisode(world, o, {}, &capture);
  ASSERT_FALSE(live.frames.empty());
  // The top camera looks straight down at the vehicle, in the image centre: with the roof drawn
  // the centre would be the roof's underside grey; cut away, it is the vehicle's orange body.
  FrameRenderer top(world, VehicleShape::Of(o.vehicle), FrameRenderSettings{CameraMode::kTop, 640, 480, 5.0});
  const render::Image& image = top.Render(live.frames.back());
  int orange = 0;
  for (int y = 220; y < 260; ++y) {
    for (int x = 300; x < 340; ++x) {
      const auto p = image.RgbAt(x, y);
      orange += p[0] > 150 && p[2] < 80 && p[1] > 50 && p[1] < 160;
    }
  }
  EXPECT_GT(orange, 3) << "no orange chassis pixel around the image centre";
  // The chase camera stays under the roof and draws it.
  FrameRenderer chase(world, VehicleShape::Of(o.vehicle), FrameRenderSettings{CameraMode::kChase, 160, 96, 5.0});
  const render::Image& under = chase.Render(live.frames.back());
  const auto sky = under.RgbAt(80, 2);
  EXPECT_LT(sky[2], 200) << "the chase view should see the roof, not the sky";
}

TEST(EpisodeLog, FilmingALogGivesTheVideoTheLiveRunWouldHave) {
  const worlds::WorldSpec world = ObstacleWorld();
  EpisodeOptions o;
  o.max_sim_time_s = 60.0;
  const std::filesystem::path log_file = std::filesystem::temp_directory_path() / "fpas_film_log_test.fpaslog";
  EpisodeLogWriter log(log_file, HeaderFor(world, o, 10.0));
  FrameCapture capture({&log});
  const EpisodeResult r = RunEpisode(world, o, {}, &capture);
  log.Finish();

  const std::filesystem::path video_file = std::filesystem::temp_directory_path() / "fpas_film_log_test.mp4";
  {
    EpisodeLogReader reader(log_file);
    EpisodeVideo video(world, reader.header().vehicle, {video_file, 10, 128, 72, CameraMode::kOverview});
    FilmEpisodeLog(reader, video);
    video.Finish();
  }
  const render::VideoInfo info = render::ProbeVideo(video_file);
  EXPECT_EQ(info.frames, log.frames());
  EXPECT_EQ(info.width, 128);
  EXPECT_EQ(info.height, 72);
  EXPECT_EQ(info.codec, "h264");
  EXPECT_EQ(info.pixel_format, "yuv420p");
  // At half the log's rate every other logged frame.
  {
    EpisodeLogReader reader(log_file);
    EpisodeVideo video(world, reader.header().vehicle, {video_file, 5, 128, 72, CameraMode::kTop});
    FilmEpisodeLog(reader, video);
    video.Finish();
  }
  EXPECT_NEAR(render::ProbeVideo(video_file).frames, r.sim_time_s * 5.0, 1.5);
}

}  // namespace
}  // namespace fpas::app
