// records/: run.json written and read back, options as JSON through their field lists, and a run
// folder that never keeps an earlier run's files.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fpas/app/records/options_json.h"
#include "fpas/app/records/run_folder.h"
#include "fpas/common/error.h"

namespace fpas::app {
namespace {

namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("fpas_run_folder_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string ErrorOf(const nlohmann::json& in) {
  EpisodeOptions options;
  try {
    records::OptionsFromJson(in, options, "run.json: options");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(OptionsJson, EveryOptionRoundTripsExactly) {
  EpisodeOptions options;
  options.planner = "grid";
  options.follower.cruise_speed_mps = 1.0 / 3.0;
  options.planner_options.fpas.stage_margin = planner::StageMargin::kFavourReactive;
  options.planner_options.shared.map.key_threads = 3;
  options.drift.yaw_drift_rad_per_m = 0.001;
  const nlohmann::ordered_json json = records::OptionsToJson(options);
  EXPECT_EQ(json["planner_options"]["fpas"]["stage_margin"], "favour-reactive");
  EpisodeOptions back;
  records::OptionsFromJson(nlohmann::json::parse(json.dump()), back, "test");
  EXPECT_EQ(records::OptionsToJson(back).dump(), json.dump());
  EXPECT_EQ(back.follower.cruise_speed_mps, 1.0 / 3.0);
}

TEST(OptionsJson, RefusesUnknownKeysWrongTypesAndValuesOutOfRange) {
  EXPECT_EQ(ErrorOf({{"lidar", {{"azimuth_sample", 10}}}}),
            "run.json: options: lidar.azimuth_sample = '10': is not a known option");
  EXPECT_EQ(ErrorOf({{"lidar", {{"threads", 100000}}}}), "run.json: options: lidar.threads = '100000': must be from 1 to 64");
  EXPECT_EQ(ErrorOf({{"stall_radius_m", "far"}}), "run.json: options: stall_radius_m = '\"far\"': must be a number");
  EXPECT_EQ(ErrorOf({{"planner_options", {{"fpas", {{"stage_margin", "sideways"}}}}}}),
            "run.json: options: planner_options.fpas.stage_margin = 'sideways': must be one of literal|favour-reactive|cost-to-go");
  EXPECT_EQ(ErrorOf({{"physics", 3}}), "run.json: options: physics = '3': must be an object");
}

TEST(RunFolder, DescriptionRoundTripsAndOlderFoldersHaveNone) {
  const records::RunFolder folder(FreshDir("description"));
  EXPECT_FALSE(folder.ReadDescription().has_value());
  records::RunDescription run;
  run.world.world = "/abs/worlds/office.yaml";
  run.world.mesh_dirs = {"/abs/meshes"};
  run.seed = 7;
  run.goals = {Vec2(1.5, -2.0), Vec2(3.0, 4.0)};
  run.options.planner = "far";
  folder.WriteDescription(run);
  const std::optional<records::RunDescription> back = folder.ReadDescription();
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->world.world, run.world.world);
  EXPECT_EQ(back->world.mesh_dirs, run.world.mesh_dirs);
  EXPECT_EQ(back->seed, 7u);
  EXPECT_EQ(back->goals, run.goals);
  EXPECT_EQ(back->options.planner, "far");
  EXPECT_FALSE(back->fpas_version.empty());
}

TEST(RunFolder, PrepareRemovesOnlyAnEarlierRunsOwnFiles) {
  const fs::path dir = FreshDir("prepare");
  for (const char* name : {"episode.fpaslog", "metrics.json", "notes.txt"}) std::ofstream(dir / name) << "old";
  fs::create_directories(dir / "graph.json");  // not a regular file: not ours to remove
  records::RunFolder(dir).PrepareForRun();
  EXPECT_FALSE(fs::exists(dir / "episode.fpaslog"));
  EXPECT_FALSE(fs::exists(dir / "metrics.json"));
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));
  EXPECT_TRUE(fs::is_directory(dir / "graph.json"));
}

TEST(RunFolder, MalformedRunJsonNamesFileAndField) {
  const fs::path dir = FreshDir("malformed");
  std::ofstream(dir / "run.json") << R"({"schema": "fpas.run/1", "fpas_version": "x", "world": {"world": 3}})";
  try {
    records::RunFolder(dir).ReadDescription();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run.json': field 'world.world' is not a string"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fpas::app
