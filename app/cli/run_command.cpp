#include "run_command.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "fpas/app/harness/episode.h"
#include "fpas/app/film/episode_log.h"
#include "fpas/app/records/run_folder.h"
#include "fpas/app/film/episode_video.h"
#include "fpas/app/film/frame_state.h"
#include "fpas/app/records/files.h"
#include "fpas/common/error.h"
#include "fpas/common/output_file.h"
#include "fpas/planner/occupancy_map.h"
#include "fpas/planner/registry.h"
#include "fpas/worlds/ground_truth.h"
#include "fpas/worlds/registry.h"
#include "fpas/worlds/world_fingerprint.h"
#include "option_fields.h"
#include "world_options.h"

namespace fpas::app {

namespace {

struct RunArguments {
  worlds::WorldSource source = worlds::WorldSource::Named("forest-small");
  std::string goals;
  std::string out_dir;
  std::string save_map;
  EpisodeOptions options;
  std::string video_file;
  std::string resolution = "1280x720";
  std::string camera = "chase";
  VideoSettings video;
  int record_fps = 30;
  bool no_record = false;
  std::vector<std::string> sets;  ///< --set KEY=VALUE, applied last
};

/// "x,y;x,y;..." -> goals. Throws InputError naming the bad item.
std::vector<Vec2> ParseGoals(const std::string& text) {
  std::vector<Vec2> goals;
  std::stringstream items(text);
  std::string item;
  int number = 0;
  while (std::getline(items, item, ';')) {
    ++number;
    double x = 0.0, y = 0.0;
    char comma = 0, extra = 0;
    std::istringstream fields(item);
    if (!(fields >> x >> comma >> y) || comma != ',' || (fields >> extra) || !std::isfinite(x) || !std::isfinite(y)) {
      throw InputError("--goals: item " + std::to_string(number) + " '" + item + "' is not 'x,y' with finite numbers");
    }
    goals.emplace_back(x, y);
  }
  if (goals.empty()) throw InputError("--goals: give at least one 'x,y'");
  return goals;
}

void PrintTable(const EpisodeResult& r) {
  std::printf("fpas run: world %s (seed %llu), planner %s (seed %llu)\n", r.world.c_str(),
              static_cast<unsigned long long>(r.world_seed), r.planner.c_str(), static_cast<unsigned long long>(r.seed));
  std::printf("%-5s %-14s %9s %9s %8s %8s %8s %7s %6s %8s %s\n", "goal", "position", "travel_m", "optimal_m", "plan_ms", "plan_med",
              "map_med", "nodes", "coll", "sim_s", "result");
  for (const GoalMetrics& g : r.goals) {
    char position[32];
    std::snprintf(position, sizeof position, "(%.1f, %.1f)", g.goal_m.x(), g.goal_m.y());
    std::printf("%-5d %-14s %9.2f %9.2f %8.2f %8.2f %8.2f %7zu %6d %8.1f %s\n", g.index, position, g.travel_distance_m,
                g.optimal_distance_m, g.planner_time_ms_mean, g.planner_time_ms_median, g.map_update_ms_median, g.graph_nodes,
                g.collisions, g.sim_time_s, ToString(g.status));
  }
  std::printf("total: travel %.2f m (optimal %.2f m), %d collisions, sim %.1f s, wall %.2f s, real-time factor %.1fx, lidar %.2f ms/scan\n",
              r.travel_distance_m, r.optimal_distance_m, r.collisions, r.sim_time_s, r.wall_time_s, r.real_time_factor,
              r.lidar_ms_median);
  std::printf("result: %s (%s)\n", r.success ? "success" : "failure", r.end_reason.c_str());
}

/// The world, seeds, planner, goals, budgets and output files.
void AddEpisodeOptions(CLI::App& cmd, RunArguments& args) {
  AddFieldOptions(cmd, args.options, &args.sets);
  cmd.add_option("--world", args.source.world, "Built-in world name or world file")->capture_default_str();
  AddSeedOption(cmd, "--world-seed", args.source.world_seed, "Seed of a procedural world");
  AddWorldFileOptions(cmd, args.source);
  // Sets both seed fields as it is parsed (after --options, before --set), so a run.json given to
  // --options keeps its seeds unless --seed is given.
  cmd.add_option_function<std::string>(
         "--seed",
         [&args](const std::string& text) {
           const std::uint64_t seed = ParseFieldValue<std::uint64_t>(FieldInfo{"seed", ""}, "--seed", "seed", text);
           args.options.planner_options.shared.seed = seed;
           args.options.lidar.noise_seed = seed;
         },
         "Seed of the planner and the sensor noise (planner_options.shared.seed and lidar.noise_seed)")
      ->type_name("INTEGER")
      ->default_str("1");
  cmd.add_option("--planner", args.options.planner, "Planner: " + [] {
    std::string names;
    for (const std::string& n : planner::PlannerNames()) names += (names.empty() ? "" : ", ") + n;
    return names;
  }())->capture_default_str();
  cmd.add_option("--goals", args.goals, "Goal sequence 'x,y;x,y;...' (default: the world's own)");
  AddFieldFlag(cmd, "--max-sim-time", args.options, "max_sim_time_s");
  AddFieldFlag(cmd, "--stall-timeout", args.options, "stall_timeout_s");
  cmd.add_option("--out", args.out_dir, "Write metrics.json and trajectory.csv into this directory");
  cmd.add_option("--save-map", args.save_map, "Write the final OctoMap (.bt, opens in octovis)");
}

/// Speed, LiDAR and map.
void AddSensorAndMapOptions(CLI::App& cmd, RunArguments& args) {
  AddFieldFlag(cmd, "--speed", args.options, "follower.cruise_speed_mps");
  AddFieldFlag(cmd, "--lidar-azimuth-samples", args.options, "lidar.azimuth_samples");
  AddFieldFlag(cmd, "--lidar-rate", args.options, "lidar.rate_hz");
  AddFieldFlag(cmd, "--map-threads", args.options, "planner_options.shared.map.key_threads");
}

/// FPAS's stage-selection options.
void AddStageOptions(CLI::App& cmd, RunArguments& args) {
  AddFieldFlag(cmd, "--stage-margin", args.options, "planner_options.fpas.stage_margin");
  AddFieldFlag(cmd, "--subgoal-switch-margin", args.options, "planner_options.fpas.subgoal_switch_margin_m");
  AddFieldFlag(cmd, "--stage-dwell", args.options, "planner_options.fpas.stage_dwell_m");
  AddFieldSwitch(cmd, "--local-frontiers-until-out-of-range", "", args.options, "planner_options.fpas.frontiers.local_until_out_of_range");
  AddFieldSwitch(cmd, "--far-obstacles-need-span", "", args.options, "planner_options.shared.map.far_obstacles_need_span");
  AddFieldSwitch(cmd, "--overhangs-unknown", "--no-overhangs-unknown", args.options, "planner_options.shared.map.overhangs_unknown");
}

/// Injected odometry drift, the video and the episode log.
void AddDriftAndFilmingOptions(CLI::App& cmd, RunArguments& args) {
  AddFieldFlag(cmd, "--lidar-noise", args.options, "lidar.range_noise_stddev_m");
  AddFieldFlag(cmd, "--odometry-scale-error", args.options, "drift.scale_error");
  cmd.add_option("--video", args.video_file, "Film the run to this .mp4 (H.264, yuv420p)");
  cmd.add_option("--video-fps", args.video.fps, "Video frames per second of sim time")->capture_default_str();
  cmd.add_option("--resolution", args.resolution, "Video size WIDTHxHEIGHT (even)")->capture_default_str();
  cmd.add_option("--camera", args.camera, "Video camera: chase, top, overview")->capture_default_str();
  AddFieldFlag(cmd, "--odometry-yaw-drift", args.options, "drift.yaw_drift_rad_per_m");
  cmd.add_option("--record-fps", args.record_fps, "Episode-log frames per second of sim time (with --out; fpas render films it)")
      ->capture_default_str();
  cmd.add_flag("--no-record", args.no_record, "Do not write OUT/episode.fpaslog");
}

/// Filming: one FrameCapture feeds the video and the episode log the same frames.
struct Filming {
  std::unique_ptr<EpisodeVideo> video;
  std::unique_ptr<EpisodeLogWriter> log;
  std::unique_ptr<FrameCapture> capture;
};

/// Every filming setting checked before anything is written (--camera is checked without --video).
VideoSettings CheckFilmingArguments(const RunArguments& args) {
  VideoSettings settings = args.video;
  settings.file = args.video_file;
  settings.camera = ParseCameraMode(args.camera);
  ParseResolution(args.resolution, &settings.width, &settings.height);
  if (args.record_fps < 1 || args.record_fps > 240) {
    throw InputError("--record-fps " + std::to_string(args.record_fps) + ": must be from 1 to 240");
  }
  // Every output is checked before the run folder is touched or the episode runs: a refused
  // target must not cost the old run's files, nor the new run's results at its end.
  if (!args.video_file.empty()) {
    if (std::filesystem::path(args.video_file).extension() != ".mp4") {
      throw InputError("--video '" + args.video_file + "': the file must end in .mp4");
    }
    CheckOutputFile(std::filesystem::absolute(args.video_file), "--video");
  }
  if (!args.save_map.empty()) CheckOutputFile(std::filesystem::absolute(args.save_map), "--save-map");
  if (!args.out_dir.empty()) records::RunFolder(args.out_dir).CheckRunFilesReplaceable();
  return settings;
}

Filming StartFilming(const RunArguments& args, const VideoSettings& settings, const records::RunDescription& run,
                     const worlds::WorldSpec& world) {
  Filming filming;
  std::vector<FrameSink*> sinks;
  if (!args.video_file.empty()) {
    filming.video = std::make_unique<EpisodeVideo>(world, VehicleShape::Of(run.options.vehicle), settings);
    sinks.push_back(filming.video.get());
  }
  if (!args.out_dir.empty() && !args.no_record) {
    EpisodeLogHeader header;
    header.world = run.world;  // absolute paths: fpas render finds the world from any folder
    header.world_fingerprint = worlds::WorldFingerprint(world);
    header.goals = run.goals;
    header.planner = run.options.planner;
    header.seed = run.seed;
    header.vehicle = VehicleShape::Of(run.options.vehicle);
    header.voxel_resolution_m = run.options.planner_options.shared.map.resolution_m;
    header.frame_rate_hz = args.record_fps;
    const records::RunFolder folder(args.out_dir);
    filming.log = std::make_unique<EpisodeLogWriter>(folder.File(records::RunFiles::kEpisodeLog), header);
    sinks.push_back(filming.log.get());
  }
  if (!sinks.empty()) filming.capture = std::make_unique<FrameCapture>(sinks);
  return filming;
}

void FinishFilming(const RunArguments& args, Filming& filming) {
  if (filming.video) {
    filming.video->Finish();
    std::printf("wrote %s: %d frames, rendering and encoding took %.2f s (%.1f frames/s)\n", args.video_file.c_str(),
                filming.video->frames(), filming.video->render_seconds(),
                filming.video->frames() / std::max(filming.video->render_seconds(), 1e-9));
  }
  if (filming.log) {
    filming.log->Finish();
    std::printf("wrote %s: %lld frames, %.2f MB; recording took %.2f s (frames %.2f s, encoding %.2f s)\n",
                records::RunFolder(args.out_dir).File(records::RunFiles::kEpisodeLog).c_str(),
                static_cast<long long>(filming.log->frames()), filming.log->compressed_bytes() / 1e6,
                filming.capture->capture_seconds() + filming.log->write_seconds(), filming.capture->capture_seconds(),
                filming.log->write_seconds());
  }
}

/// The effective run: options with the seeds, the world with --goals, every input checked.
records::RunDescription DescribeRun(const RunArguments& args, worlds::WorldSpec* world) {
  records::RunDescription run;
  run.options = args.options;
  run.options.save_map_path = args.save_map;
  ApplyFieldSettings(args.sets, run.options);
  CheckAllFields(run.options, "fpas run: options");  // flags reach the same ranges as --set and run.json
  run.seed = run.options.planner_options.shared.seed;
  run.world = records::AbsoluteWorldSource(args.source);
  *world = worlds::LoadWorld(args.source);
  if (!args.goals.empty()) {
    world->goals = ParseGoals(args.goals);
    worlds::ValidateWorldSpec(*world);
    worlds::CheckStartAndGoalsFree(*world, worlds::GroundTruthOptions{});
  }
  run.goals = world->goals;
  CheckEpisodeInputs(*world, run.options);
  return run;
}

int Run(const RunArguments& args) {
  worlds::WorldSpec world;
  const records::RunDescription run = DescribeRun(args, &world);
  const VideoSettings video_settings = CheckFilmingArguments(args);
  const std::optional<records::RunFolder> folder =
      args.out_dir.empty() ? std::nullopt : std::optional<records::RunFolder>(args.out_dir);
  if (!args.save_map.empty()) PrepareOutputDirectory(std::filesystem::absolute(args.save_map).parent_path());
  if (folder) folder->PrepareForRun();  // after every input check: a refused run leaves the folder as it was
  if (folder) folder->WriteDescription(run);

  const worlds::GroundTruth truth = worlds::ComputeGroundTruth(world, worlds::GroundTruthOptions{});
  std::vector<double> optimal;
  for (const worlds::GoalLeg& leg : truth.legs) {
    if (!leg.problem.empty()) std::cerr << "fpas: warning: " << leg.problem << "\n";
    optimal.push_back(leg.optimum.reachable ? leg.optimum.length_m : 0.0);
  }

  Filming filming = StartFilming(args, video_settings, run, world);
  EpisodeResult result = RunEpisode(world, run.options, optimal, filming.capture.get());
  result.world_seed = args.source.world_seed;
  result.world_source = args.source.world;
  PrintTable(result);
  FinishFilming(args, filming);
  if (folder) {
    folder->WriteResult(result);
    std::printf("wrote %s, %s, %s, %s and %s\n", folder->File(records::RunFiles::kRun).c_str(),
                folder->File(records::RunFiles::kMetrics).c_str(), folder->File(records::RunFiles::kTrajectory).c_str(),
                folder->File(records::RunFiles::kGraph).c_str(), folder->File(records::RunFiles::kPlanTrace).c_str());
  }
  return result.success ? 0 : 1;
}
}  // namespace

Command AddRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* cmd = app.add_subcommand("run", "Run one closed-loop planner episode over a world's goal sequence");
  AddEpisodeOptions(*cmd, *args);
  AddSensorAndMapOptions(*cmd, *args);
  AddStageOptions(*cmd, *args);
  AddDriftAndFilmingOptions(*cmd, *args);
  return {cmd, [args]() { return Run(*args); }};
}

}  // namespace fpas::app
