// The episode list and its shards: no episode lost, none run twice, the order documented.
#include "fpas/app/sweep/sweep.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

#include "fpas/app/sweep/suite.h"
#include "fpas/app/sweep/sweep_runner.h"
#include "fpas/common/error.h"

namespace fpas::app::sweep {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(EpisodeList, WorldThenPlannerThenSeedInTheGivenOrder) {
  const std::vector<SweepEpisode> list = MakeEpisodeList({"tunnel", "forest"}, {"fpas", "fpas-fixed"}, 2);
  ASSERT_EQ(list.size(), 8u);
  std::vector<std::string> labels;
  for (const SweepEpisode& e : list) labels.push_back(EpisodeLabel(e));
  EXPECT_THAT(labels, ElementsAre("tunnel/fpas/seed-1", "tunnel/fpas/seed-2", "tunnel/fpas-fixed/seed-1",
                                  "tunnel/fpas-fixed/seed-2", "forest/fpas/seed-1", "forest/fpas/seed-2",
                                  "forest/fpas-fixed/seed-1", "forest/fpas-fixed/seed-2"));
  for (std::size_t k = 0; k < list.size(); ++k) EXPECT_EQ(list[k].index, k);
}

TEST(Shards, PartitionTheEpisodeListExactly) {
  // The default sweep's size (3 worlds x 5 planners x 10 seeds) and a small odd one.
  for (const int seeds : {10, 1}) {
    const std::vector<SweepEpisode> list =
        MakeEpisodeList({"forest", "tunnel", "garage"}, {"fpas", "dsvp-rrt", "far", "grid", "fpas-fixed"}, seeds);
    for (std::size_t count = 1; count <= list.size() + 3; ++count) {
      std::map<std::size_t, int> runs;  // episode index -> how many shards hold it
      std::size_t smallest = list.size(), largest = 0;
      for (std::size_t i = 0; i < count; ++i) {
        const std::vector<SweepEpisode> shard = SelectShard(list, {i, count});
        smallest = std::min(smallest, shard.size());
        largest = std::max(largest, shard.size());
        for (std::size_t k = 0; k < shard.size(); ++k) {
          ++runs[shard[k].index];
          EXPECT_EQ(shard[k], list[shard[k].index]) << "a shard holds the list's own episodes";
          EXPECT_EQ(shard[k].index % count, i);
          if (k > 0) {
            EXPECT_LT(shard[k - 1].index, shard[k].index) << "list order kept";
          }
        }
      }
      ASSERT_EQ(runs.size(), list.size()) << count << " shards lose an episode";
      for (const auto& [index, times] : runs)
        EXPECT_EQ(times, 1) << "episode " << index << " with " << count << " shards";
      EXPECT_LE(largest - smallest, 1u) << "round-robin shards are balanced";
    }
  }
}

TEST(Shards, ParseIsZeroBased) {
  const Shard s = ParseShard("2/5");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 5u);
  EXPECT_EQ(ParseShard("0/1").count, 1u);
  EXPECT_THAT(ErrorOf([] { ParseShard("5/5"); }), HasSubstr("0-based, so i must be 0..4"));
  EXPECT_THAT(ErrorOf([] { ParseShard("1/0"); }), HasSubstr("N must be at least 1"));
  for (const char* bad : {"", "3", "a/4", "1/b", "-1/4", "1/2/3", " 1/2", "1/2 "}) {
    EXPECT_THAT(ErrorOf([bad] { ParseShard(bad); }), HasSubstr("is not 'i/N'")) << "'" << bad << "'";
  }
}

TEST(NameList, ChecksEveryNameAndListsTheValidOnes) {
  const std::vector<std::string> valid = {"fpas", "fpas-fixed"};
  EXPECT_THAT(ParseNameList("--planners", "fpas-fixed,fpas", valid), ElementsAre("fpas-fixed", "fpas"));
  EXPECT_EQ(ErrorOf([&] { ParseNameList("--planners", "fpas,magic", valid); }),
            "--planners: unknown name 'magic'; valid: fpas, fpas-fixed");
  EXPECT_THAT(ErrorOf([&] { ParseNameList("--planners", "fpas,fpas", valid); }), HasSubstr("'fpas' is listed twice"));
  EXPECT_THAT(ErrorOf([&] { ParseNameList("--planners", "fpas,,fpas-fixed", valid); }), HasSubstr("empty name"));
  EXPECT_THAT(ErrorOf([&] { ParseNameList("--planners", "", valid); }), HasSubstr("at least one name"));
  EXPECT_THAT(ErrorOf([] { MakeEpisodeList({"forest"}, {"fpas"}, 0); }), HasSubstr("--seeds 0"));
}

TEST(EpisodeCommand, RunsTheSameBinaryIntoTheFixedLayout) {
  SweepOptions options;
  options.sweep_dir = "/data/sweep";
  options.executable_name = "/opt/fpas";
  options.world_seed = 3;
  const SweepEpisode e{"garage", "fpas-fixed", 7, 0};
  EXPECT_EQ(EpisodeDirectory(options.sweep_dir, e), "/data/sweep/garage/fpas-fixed/seed-7");
  EXPECT_THAT(EpisodeCommand(e, options),
              ElementsAre("/opt/fpas", "run", "--world", "garage", "--world-seed", "3", "--seed", "7", "--planner",
                          "fpas-fixed", "--out", "/data/sweep/garage/fpas-fixed/seed-7"));
  options.max_sim_time_s = 90.5;
  const std::vector<std::string> with_budget = EpisodeCommand(e, options);
  EXPECT_THAT(std::vector<std::string>(with_budget.end() - 2, with_budget.end()),
              ElementsAre("--max-sim-time", "90.5"));
  // --run-args: appended to every episode, after the fixed part.
  options.extra_run_args = {"--stage-margin", "favour-reactive"};
  const std::vector<std::string> with_extras = EpisodeCommand(e, options);
  EXPECT_THAT(std::vector<std::string>(with_extras.end() - 4, with_extras.end()),
              ElementsAre("--max-sim-time", "90.5", "--stage-margin", "favour-reactive"));
}


// ---- world files and suites (fpas/app/sweep/suite.h) ----

const std::vector<std::string> kBuiltins = {"forest", "forest-small", "tunnel", "garage", "flat"};

std::string WorldData(const std::string& name) { return std::string(FPAS_SOURCE_DIR) + "/tests/worlds/data/" + name; }

/// A suite file in a fresh temporary folder beside a copy-free reference to the test data.
std::filesystem::path WriteSuite(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "fpas_suite_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / name;
  std::ofstream(file) << text;
  return file;
}

TEST(WorldList, TakesBuiltinNamesAndWorldFiles) {
  const std::vector<SweepWorld> w =
      ParseWorldList("forest," + WorldData("tiny.yaml") + "," + WorldData("mrpb_room/map.yaml"), kBuiltins);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[0].label, "forest");
  EXPECT_TRUE(w[0].base.empty());
  EXPECT_EQ(w[1].label, "tiny");
  EXPECT_EQ(w[1].base, WorldData("tiny.yaml"));
  EXPECT_EQ(w[2].label, "map");
  EXPECT_EQ(WorldArgument("out/s", w[0]), "forest");
  EXPECT_EQ(WorldArgument("out/s", w[1]), "out/s/worlds/tiny.yaml");
  EXPECT_THAT(ErrorOf([] { ParseWorldList("mars", kBuiltins); }), HasSubstr("--worlds: unknown name 'mars'"));
  EXPECT_THAT(ErrorOf([] { ParseWorldList("nowhere/a.yaml", kBuiltins); }),
              HasSubstr("world file 'nowhere/a.yaml' does not exist"));
  EXPECT_THAT(ErrorOf([] { ParseWorldList("flat,flat", kBuiltins); }), HasSubstr("listed twice"));
}

TEST(Suite, OneWorldPerEntryAndScenario) {
  const std::filesystem::path suite = WriteSuite("good.yaml",
                                                 "description: test\n"
                                                 "entries:\n"
                                                 "  - world: " + WorldData("mrpb_room/map.yaml") + "\n"
                                                 "    label: room\n"
                                                 "    options: {scale: 2, wall_height: 1.5}\n"
                                                 "    scenarios: [1, 0]\n"
                                                 "  - world: " + WorldData("tiny.map") + "\n"
                                                 "    options: {cell_size: 2}\n"
                                                 "    scenarios: all\n"
                                                 "  - world: " + WorldData("tiny.yaml") + "\n");
  const std::vector<SweepWorld> w = LoadSuite(suite, kBuiltins);
  EXPECT_THAT(Labels(w), ElementsAre("room-s1", "room-s0", "tiny-s0", "tiny-s1", "tiny"));
  EXPECT_EQ(w[0].scenario_index, 1u);
  EXPECT_EQ(w[0].options.scale, 2.0);
  EXPECT_FALSE(w[4].scenario_index);
  const std::string text = SweepWorldFileText(w[0]);
  EXPECT_THAT(text, HasSubstr("name: room-s1"));
  EXPECT_THAT(text, HasSubstr("base: " + WorldData("mrpb_room/map.yaml")));
  EXPECT_THAT(text, HasSubstr("scale: 2"));
  EXPECT_THAT(text, HasSubstr("scenario_index: 1"));
  EXPECT_THAT(SweepWorldFileText(w[4]), Not(HasSubstr("base_options")));
}

TEST(Suite, BadInputNamesFileFieldAndValue) {
  const std::string room = WorldData("mrpb_room/map.yaml");
  const auto error = [](const std::string& text) {
    return ErrorOf([&] { LoadSuite(WriteSuite("bad.yaml", text), kBuiltins); });
  };
  EXPECT_THAT(error("entries:\n  - world: missing.yaml\n"),
              HasSubstr("bad.yaml:2: entries[0].world 'missing.yaml' does not exist"));
  EXPECT_THAT(error("entries:\n  - world: " + room + "\n    scenario: [0]\n"),
              HasSubstr("bad.yaml:3: entries[0] has an unknown key 'scenario' (did you mean 'scenarios'?) (allowed: world, label, options, scenarios)"));
  EXPECT_THAT(error("entris: []\n"), HasSubstr("bad.yaml:1: the suite has an unknown key 'entris'"));
  EXPECT_THAT(error("entries:\n  - world: " + room + "\n    scenarios: [0, 7]\n"),
              HasSubstr("bad.yaml:3: entries[0].scenarios[1] is scenario index 7, out of range: '" +
                        WorldData("mrpb_room/config.txt") + "' has 2 scenarios (indices 0..1)"));
  EXPECT_THAT(error("entries:\n  - world: " + room + "\n    scenarios: [-1]\n"),
              HasSubstr("entries[0].scenarios[0] must be a whole number >= 0 (value: -1)"));
  EXPECT_THAT(error("entries:\n  - world: " + room + "\n    options: {scale: -2}\n"),
              HasSubstr("entries[0].options.scale must be a positive number (value: -2)"));
  EXPECT_THAT(error("entries:\n  - world: " + WorldData("tiny.yaml") + "\n    options: {scale: 2}\n"),
              HasSubstr("entries[0].options.scale applies to ROS maps only"));
  EXPECT_THAT(error("entries:\n  - world: " + WorldData("tiny.yaml") + "\n    scenarios: [0]\n"),
              HasSubstr("has no scenario file"));
  EXPECT_THAT(error("entries:\n  - world: " + room + "\n    label: forest\n"),
              HasSubstr("entries[0].label 'forest' is the name of a built-in world"));
  EXPECT_THAT(error("entries:\n  - world: " + room + "\n    label: a\n  - world: " + room + "\n    label: a\n"),
              HasSubstr("entries[1].label gives the label 'a', which an earlier entry has"));
  EXPECT_THAT(ErrorOf([] { LoadSuite("no/such/suite.yaml", kBuiltins); }),
              HasSubstr("suite file 'no/such/suite.yaml' does not exist"));
}

/// The suites the project ships parse, and every scenario index they name exists in its map's file.
std::vector<SweepWorld> ShippedSuite(const std::string& name) {
  return LoadSuite(std::filesystem::path(FPAS_SOURCE_DIR) / "worlds/suites" / name, kBuiltins);
}

TEST(Suite, ExternalDevParses) {
  const std::filesystem::path data = std::filesystem::path(FPAS_SHARED_DIR) / "data/external";
  if (!std::filesystem::exists(data)) GTEST_SKIP() << "external maps not found at " << data << " (../shared is absent)";
  const std::vector<SweepWorld> w = ShippedSuite("external-dev.yaml");
  ASSERT_EQ(w.size(), 24u);  // MRPB 3 + 3 + 3 + 1 tests, MovingAI 4 x 3 + 2 scenarios
  EXPECT_EQ(w.front().label, "mrpb-maze-s0");
  EXPECT_EQ(w.front().options.scale, 2.0);
  EXPECT_EQ(w.back().label, "maze512-s525");
  EXPECT_EQ(w.back().options.cell_size, 0.3);
}

TEST(Suite, AedeParses) {
  const std::filesystem::path data = std::filesystem::path(FPAS_SHARED_DIR) / "data/aede";
  if (!std::filesystem::exists(data)) GTEST_SKIP() << "AEDE data not found at " << data << " (../shared is absent)";
  EXPECT_THAT(Labels(ShippedSuite("aede.yaml")), ElementsAre("aede-forest", "aede-tunnel"));
}

}  // namespace
}  // namespace fpas::app::sweep
