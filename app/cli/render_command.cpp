#include "render_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "fpas/app/film/episode_log.h"
#include "fpas/app/film/episode_video.h"
#include "fpas/app/records/run_folder.h"
#include "fpas/common/error.h"
#include "fpas/common/stopwatch.h"
#include "fpas/worlds/world_fingerprint.h"

namespace fpas::app {

namespace {

struct RenderArguments {
  std::string run_dir;
  std::string video_file;
  std::string camera = "chase";
  std::string resolution = "1280x720";
  int fps = 0;
};

int Render(const RenderArguments& args) {
  // Every check before any work: the folder, the settings, the log (read through once), the world.
  const std::filesystem::path dir(args.run_dir);
  if (!std::filesystem::is_directory(dir)) throw InputError("run folder '" + dir.string() + "' does not exist");
  VideoSettings settings;
  settings.camera = ParseCameraMode(args.camera);
  ParseResolution(args.resolution, &settings.width, &settings.height);
  if (args.fps < 0) throw InputError("--video-fps " + std::to_string(args.fps) + ": must be positive (0: the log's rate)");

  const std::filesystem::path log_file = records::RunFolder(dir).File(records::RunFiles::kEpisodeLog);
  if (!std::filesystem::exists(log_file)) {
    throw InputError("run folder '" + dir.string() + "' has no " + records::RunFiles::kEpisodeLog +
                     " (the run was made without --out, or with --no-record)");
  }
  EpisodeLogReader log(log_file);
  const EpisodeLogHeader& header = log.header();
  worlds::WorldSpec world = worlds::LoadWorld(header.world);
  if (worlds::WorldFingerprint(world) != header.world_fingerprint) {
    throw InputError("world '" + header.world.world + "' (seed " + std::to_string(header.world.world_seed) +
                     ") no longer matches the one '" + log_file.string() + "' was recorded in");
  }
  world.goals = header.goals;
  settings.fps = args.fps > 0 ? args.fps : static_cast<int>(std::lround(header.frame_rate_hz));
  settings.file = args.video_file.empty() ? dir / ("video-" + std::string(ToString(settings.camera)) + ".mp4")
                                          : std::filesystem::path(args.video_file);
  EpisodeVideo video(world, header.vehicle, settings);

  const Stopwatch wall;
  FilmEpisodeLog(log, video);
  video.Finish();
  const double seconds = wall.ElapsedSeconds();
  std::printf("fpas render: %s, planner %s in world %s; %lld logged frames at %.0f fps\n", log_file.c_str(),
              header.planner.c_str(), header.world.world.c_str(), static_cast<long long>(log.frame_count()), header.frame_rate_hz);
  std::printf("wrote %s: %d frames at %dx%d, %d fps, camera %s; reading, rendering and encoding took %.2f s (%.1f frames/s)\n",
              settings.file.c_str(), video.frames(), settings.width, settings.height, settings.fps, ToString(settings.camera), seconds,
              video.frames() / std::max(seconds, 1e-9));
  return 0;
}

}  // namespace

Command AddRenderCommand(CLI::App& app) {
  auto args = std::make_shared<RenderArguments>();
  CLI::App* cmd = app.add_subcommand("render", "Film a finished run again from its episode log (no physics, no planner)");
  cmd->add_option("run_dir", args->run_dir, "Run folder written by fpas run --out (holds episode.fpaslog)")->required();
  cmd->add_option("--video", args->video_file, "Output .mp4 (default: RUN_DIR/video-CAMERA.mp4)");
  cmd->add_option("--camera", args->camera, "Camera: chase, top, overview")->capture_default_str();
  cmd->add_option("--resolution", args->resolution, "Video size WIDTHxHEIGHT (even)")->capture_default_str();
  cmd->add_option("--video-fps", args->fps, "Frames per second of sim time (0: the rate the log was recorded at)")->capture_default_str();
  return {cmd, [args]() { return Render(*args); }};
}

}  // namespace fpas::app
