// `fpas report` on a hand-made sweep folder (tests/fixtures/report/sweep): three forest fpas
// episodes (one did not reach goal 3), forest fpas-fixed with one good, one cut-off (corrupt),
// one timed-out (status.json only) and one never-finished (log only) episode, and the garage with
// a field of the wrong type. The numbers are chosen so every cell can be checked by hand. Only the
// forest fpas episodes record contact_time_s and min_clearance_m (the rest stand for runs from
// before they were measured).
#include "fpas/app/sweep/report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "fpas/common/error.h"

namespace fpas::app::sweep {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const fs::path kFixture = fs::path(FPAS_SOURCE_DIR) / "tests/fixtures/report";

std::string ReadText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

const PaperTableRow& Row(const Report& r, const std::string& world, int goal, const std::string& planner) {
  for (const PaperTableRow& row : r.paper_rows) {
    if (row.world == world && row.goal == goal && row.planner == planner) return row;
  }
  throw std::runtime_error("no row " + world + " goal " + std::to_string(goal) + " " + planner);
}

const OutcomeRow& Outcome(const Report& r, const std::string& world, const std::string& planner) {
  for (const OutcomeRow& row : r.outcome_rows) {
    if (row.world == world && row.planner == planner) return row;
  }
  throw std::runtime_error("no outcome row " + world + " " + planner);
}

class ReportOnFixture : public ::testing::Test {
 protected:
  BenchFolder folder_ = LoadBenchFolder(kFixture / "sweep");
  Report report_ = BuildReport(folder_);
};

TEST_F(ReportOnFixture, SaysWhichFilesItLeftOutAndWhy) {
  ASSERT_EQ(folder_.problems.size(), 3u);
  EXPECT_EQ(folder_.problems[0].path, "forest/fpas-fixed/seed-2/metrics.json");
  EXPECT_THAT(folder_.problems[0].why, HasSubstr("is not valid JSON (parse error at byte"));
  EXPECT_EQ(folder_.problems[1].path, "forest/fpas-fixed/seed-4/metrics.json");
  EXPECT_THAT(folder_.problems[1].why, HasSubstr("is missing, and no status.json"));
  EXPECT_EQ(folder_.problems[2].path, "garage/fpas/seed-2/metrics.json");
  EXPECT_EQ(folder_.problems[2].why, "field 'travel_distance_m' is not a number");
  // ... and reports the rest: 6 episodes with metrics and the failed run.
  EXPECT_EQ(report_.episodes_with_metrics, 6u);
  EXPECT_EQ(report_.failed_runs, 1u);
}

TEST_F(ReportOnFixture, PaperTableCellsByHand) {
  // Goal 1, fpas: times 2, 4, 3 ms -> 3 ± 1; travel 90, 110, 100 m -> 100 ± 10. Paper: 4.42 ms, 92.17 m.
  const PaperTableRow& g1 = Row(report_, "forest", 1, "fpas");
  EXPECT_EQ(g1.planner_time_ms.n, 3u);
  EXPECT_DOUBLE_EQ(g1.planner_time_ms.mean, 3.0);
  EXPECT_DOUBLE_EQ(g1.planner_time_ms.sd, 1.0);
  EXPECT_DOUBLE_EQ(g1.travel_distance_m.mean, 100.0);
  EXPECT_DOUBLE_EQ(g1.travel_distance_m.sd, 10.0);
  EXPECT_EQ(g1.paper_planner_time_ms, 4.42);
  EXPECT_EQ(g1.paper_travel_distance_m, 92.17);
  // Goal 3: seed 3 did not reach it, so only seeds 1 and 2 (4 and 6 ms) count.
  const PaperTableRow& g3 = Row(report_, "forest", 3, "fpas");
  EXPECT_EQ(g3.planner_time_ms.n, 2u);
  EXPECT_DOUBLE_EQ(g3.planner_time_ms.mean, 5.0);
  EXPECT_DOUBLE_EQ(g3.planner_time_ms.sd, std::sqrt(2.0));
  // The whole episode, successful seeds 1 and 2: time = mean of the goal means (3 and 5 ms), travel 440 and 420 m.
  const PaperTableRow& all = Row(report_, "forest", 0, "fpas");
  EXPECT_EQ(all.travel_distance_m.n, 2u);
  EXPECT_DOUBLE_EQ(all.planner_time_ms.mean, 4.0);
  EXPECT_DOUBLE_EQ(all.travel_distance_m.mean, 430.0);
  EXPECT_DOUBLE_EQ(all.travel_distance_m.min, 420.0);
  EXPECT_DOUBLE_EQ(all.travel_distance_m.max, 440.0);
  EXPECT_EQ(all.paper_planner_time_ms, 3.14);
  EXPECT_EQ(all.paper_travel_distance_m, 436.69);
  // The paper has no fpas-fixed row in the forest, but its ablation gives the garage one.
  EXPECT_FALSE(Row(report_, "forest", 0, "fpas-fixed").paper_planner_time_ms);
  EXPECT_EQ(Row(report_, "garage", 0, "fpas-fixed").paper_travel_distance_m, 496.39);
}

TEST_F(ReportOnFixture, OutcomeCellsByHand) {
  const OutcomeRow& fpas = Outcome(report_, "forest", "fpas");
  EXPECT_EQ(fpas.episodes, 3u);
  EXPECT_EQ(fpas.successes, 2u);
  EXPECT_DOUBLE_EQ(fpas.collisions.mean, 1.0);  // 0, 2, 1
  // Suboptimality of the successful ones: 440 / 400 and 420 / 400.
  EXPECT_DOUBLE_EQ(fpas.suboptimality.mean, 1.075);
  // Map update per scan, cycle-weighted: seed 2 (500 + 600 + 1400) / 400 = 6.25; seeds 1 and 3: 4.
  EXPECT_DOUBLE_EQ(fpas.map_update_ms.mean, 4.75);
  EXPECT_DOUBLE_EQ(fpas.wall_time_s.mean, 70.0);
  EXPECT_DOUBLE_EQ(fpas.wall_time_s.sd, 20.0);
  // No contact: seed 1 only (0, 2 and 1 collisions); min clearance 0.8, 0, 0.35 m -> median 0.35.
  EXPECT_EQ(fpas.with_metrics, 3u);
  EXPECT_EQ(fpas.no_contact, 1u);
  EXPECT_EQ(fpas.min_clearance_n, 3u);
  EXPECT_EQ(fpas.min_clearance_median_m, 0.35);
  // The timed-out run counts against the success rate; the corrupt and the unfinished do not count.
  const OutcomeRow& fixed = Outcome(report_, "forest", "fpas-fixed");
  EXPECT_EQ(fixed.with_metrics, 1u);
  EXPECT_EQ(fixed.no_contact, 1u);
  EXPECT_FALSE(fixed.min_clearance_median_m) << "its metrics.json predates min_clearance_m";
  EXPECT_EQ(fixed.episodes, 2u);
  EXPECT_EQ(fixed.successes, 1u);
  EXPECT_EQ(fixed.failed_runs, 1u);
  ASSERT_EQ(report_.unsuccessful.size(), 2u);
  EXPECT_EQ(report_.unsuccessful[0].result, "goal 3 unreachable");
  EXPECT_EQ(report_.unsuccessful[1].result, "run failed: timed out after 600 s of wall time (process group killed)");
}

TEST_F(ReportOnFixture, ReadsTheClearanceFieldsAndAcceptsFilesWithoutThem) {
  const EpisodeEntry& seed1 = folder_.episodes[0];
  ASSERT_EQ(seed1.world + "/" + seed1.planner + "/" + std::to_string(seed1.seed), "forest/fpas/1");
  EXPECT_EQ(seed1.metrics->min_clearance_m, 0.8);
  EXPECT_EQ(seed1.metrics->contact_time_s, 0.0);
  ASSERT_EQ(seed1.metrics->goals.size(), 3u);
  EXPECT_EQ(seed1.metrics->goals[1].min_clearance_m, 1.2);
  EXPECT_EQ(seed1.metrics->goals[2].min_clearance_m, 2.0);
  const EpisodeEntry& seed2 = folder_.episodes[1];
  EXPECT_EQ(seed2.metrics->contact_time_s, 0.4);
  EXPECT_FALSE(seed2.metrics->goals[0].min_clearance_m) << "a goal without the field";
  EXPECT_FALSE(seed2.metrics->goals[0].contact_time_s);
}

TEST_F(ReportOnFixture, AblationCellsByHand) {
  ASSERT_EQ(report_.ablation_rows.size(), 6u);
  const AblationRow& nodes = report_.ablation_rows[3];  // garage, graph nodes at the end
  EXPECT_EQ(nodes.world, "garage");
  EXPECT_EQ(nodes.metric, "graph_nodes");
  EXPECT_DOUBLE_EQ(nodes.fixed.mean, 2600.0);
  EXPECT_DOUBLE_EQ(nodes.adaptive.mean, 1800.0);
  EXPECT_EQ(nodes.paper_fixed, 2633.0);
  EXPECT_EQ(nodes.paper_adaptive, 1839.0);
  EXPECT_DOUBLE_EQ(report_.ablation_rows[4].adaptive.mean, 5.25);  // (5 + 5.5) / 2
  EXPECT_FALSE(report_.ablation_rows[0].paper_fixed) << "the paper's ablation is the garage only";
}

TEST_F(ReportOnFixture, MarkdownIsTheExpectedTable) {
  // expected.md was checked cell by cell against the hand computations above.
  EXPECT_EQ(FormatMarkdown(report_), ReadText(kFixture / "expected.md"));
}

TEST_F(ReportOnFixture, CsvHasOneNumberPerRow) {
  const std::string csv = FormatCsv(report_);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "table,world,goal,planner,metric,n,mean,sd,min,max,paper");
  EXPECT_THAT(csv, HasSubstr("\npaper,forest,1,fpas,planner_time_ms,3,3,1,2,4,4.42\n"));
  EXPECT_THAT(csv, HasSubstr("\npaper,forest,all,fpas,travel_distance_m,2,430,14.14213562,420,440,436.69\n"));
  EXPECT_THAT(csv, HasSubstr("\noutcome,forest,all,fpas-fixed,success_rate,2,0.5,,,,\n"));
  EXPECT_THAT(csv, HasSubstr("\noutcome,forest,all,fpas,no_contact,3,1,,,,\n"));
  EXPECT_THAT(csv, HasSubstr("\noutcome,forest,all,fpas,min_clearance_median_m,3,0.35,,,,\n"));
  EXPECT_THAT(csv, HasSubstr("\noutcome,forest,all,fpas-fixed,min_clearance_median_m,0,,,,,\n"));
  EXPECT_THAT(csv, HasSubstr("\nablation,garage,all,fpas,graph_nodes,1,1800,0,1800,1800,1839\n"));
}

TEST(Report, AFolderWithoutEpisodesIsAnInputError) {
  EXPECT_THROW(LoadBenchFolder(kFixture / "no-such-folder"), InputError);
  try {
    LoadBenchFolder(kFixture / "sweep" / "forest");  // one level too deep: planners look like worlds
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("holds no episode folder (<world>/<planner>/seed-<S>)"));
  }
}

}  // namespace
}  // namespace fpas::app::sweep
