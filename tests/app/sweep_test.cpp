// The episode list and its shards: no episode lost, none run twice, the order documented.
#include "fpas/app/sweep/sweep.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "fpas/app/sweep/sweep_runner.h"
#include "fpas/common/error.h"

namespace fpas::app::sweep {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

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

}  // namespace
}  // namespace fpas::app::sweep
