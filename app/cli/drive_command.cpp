#include "drive_command.h"

#include <cstdio>
#include <iostream>
#include <memory>

#include "fpas/app/harness/drive.h"
#include "fpas/app/records/files.h"
#include "fpas/app/records/run_folder.h"
#include "fpas/worlds/registry.h"
#include "world_options.h"

namespace fpas::app {

namespace {

struct DriveArguments {
  worlds::WorldSource source = worlds::WorldSource::Named("flat");
  std::string path_file;
  std::string out_dir;
  std::string vehicle = "rover";
  DriveOptions options;
};

void PrintSummary(const DriveResult& r, const std::string& world_name) {
  std::printf("fpas drive: world %s\n", world_name.c_str());
  std::printf("  reached end          %s%s\n", r.reached_end ? "yes" : "no",
              r.stuck ? " (stuck)" : (r.timed_out ? " (sim-time budget ran out)" : ""));
  std::printf("  travel distance      %.2f m\n", r.travel_distance_m);
  std::printf("  cross-track error    max %.3f m, RMS %.3f m\n", r.max_cross_track_error_m, r.rms_cross_track_error_m);
  std::printf("  collisions           %zu\n", r.collisions.size());
  for (const sim::ContactEvent& c : r.collisions) {
    std::printf("    at t = %.2f s with %s at (%.2f, %.2f)\n", c.start_time_s, c.obstacle_name.c_str(), c.position_world.x(),
                c.position_world.y());
  }
  std::printf("  sim time             %.2f s\n", r.sim_time_s);
  std::printf("  wall time            %.3f s\n", r.wall_time_s);
  std::printf("  real-time factor     %.1fx\n", r.real_time_factor);
  if (r.lidar_scans > 0) {
    std::printf("  lidar                %d scans of %d rays, median %.2f ms per scan\n", r.lidar_scans, r.rays_per_scan,
                r.lidar_scan_ms_median);
  } else {
    std::printf("  lidar                off\n");
  }
}

}  // namespace

Command AddDriveCommand(CLI::App& app) {
  auto args = std::make_shared<DriveArguments>();
  CLI::App* cmd = app.add_subcommand("drive", "Drive the vehicle along a waypoint file (pure pursuit, no planner)");
  cmd->add_option("--world", args->source.world, "Built-in world name or world file")->capture_default_str();
  AddSeedOption(*cmd, "--world-seed", args->source.world_seed, "Seed of a procedural world");
  AddWorldFileOptions(*cmd, args->source);
  cmd->add_option("--path", args->path_file, "Waypoint file: one 'x y' per line (metres, world frame)")->required();
  cmd->add_option("--out", args->out_dir, "Write trajectory.csv into this directory");
  cmd->add_option("--vehicle", args->vehicle, "Vehicle preset")->capture_default_str();
  cmd->add_option("--speed", args->options.follower.cruise_speed_mps, "Cruise speed (m/s)")->capture_default_str();
  cmd->add_option("--max-sim-time", args->options.max_sim_time_s, "Sim-time budget in seconds (0: 3 x path time + 30 s)")
      ->capture_default_str();
  cmd->add_flag("--no-lidar", [args](std::int64_t) { args->options.lidar_enabled = false; }, "Do not run the LiDAR");
  cmd->add_option("--lidar-azimuth-samples", args->options.lidar.azimuth_samples, "LiDAR samples per ring")->capture_default_str();
  cmd->add_option("--lidar-threads", args->options.lidar.threads, "LiDAR ray-casting threads")->capture_default_str();
  cmd->add_option("--lidar-noise", args->options.lidar.range_noise_stddev_m, "LiDAR range noise std dev (m)")->capture_default_str();
  AddSeedOption(*cmd, "--seed", args->options.lidar.noise_seed, "Seed of the sensor noise");

  return {cmd, [args]() {
            DriveOptions options = args->options;
            options.vehicle = vehicles::VehiclePreset(args->vehicle);
            // Check everything the user gave before any work starts: every option against its
            // field's range (as run does), the path, the world, the output's name.
            CheckAllFields(options, "fpas drive: options");
            CheckFieldValue(FieldInfo{"max_sim_time_s", "", 0.0, 1e7}, "--max-sim-time", "max_sim_time_s", options.max_sim_time_s);
            const Path2 path = ReadPathFile(args->path_file);
            const worlds::WorldSpec world = worlds::LoadWorld(args->source);
            if (!args->out_dir.empty()) records::RunFolder(args->out_dir).CheckRunFilesReplaceable();
            // A folder reused from an earlier run: its files go, so none is plotted as this drive's.
            if (!args->out_dir.empty()) records::RunFolder(args->out_dir).PrepareForRun();

            const DriveResult result = RunDrive(world, path, options);
            PrintSummary(result, world.name);
            if (!args->out_dir.empty()) {
              const std::filesystem::path file = records::RunFolder(args->out_dir).File(records::RunFiles::kTrajectory);
              WriteFileAtomically(file, TrajectoryCsv(result.trajectory));
              std::printf("  wrote                %s\n", file.c_str());
            }
            return result.reached_end ? 0 : 1;
          }};
}

}  // namespace fpas::app
