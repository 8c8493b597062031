// The per-leg resource figures (metrics.json goals[].resources, docs/metrics.md) of a short run:
// present, consistent with the rest of the record and growing the way the state grows. No timing
// and no absolute memory is asserted: those belong to the soak (docs/performance.md).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "fpas/app/harness/episode.h"
#include "fpas/app/harness/process_memory.h"
#include "fpas/app/records/metrics.h"
#include "fpas/worlds/registry.h"

namespace fpas::app {
namespace {

TEST(ProcessMemory, ThePeakIsAtLeastTheCurrentResidentSet) {
  const ProcessMemory memory = ReadProcessMemory();
  EXPECT_GT(memory.rss_mib, 0.0);
  EXPECT_GE(memory.peak_rss_mib, memory.rss_mib);
}

TEST(LegResources, EveryDrivenLegRecordsTheStateItEndedWith) {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  // Two short legs, then one the sim-time budget never lets start.
  world.goals = {Vec2(5, 0), Vec2(5, 5), Vec2(-60, 60)};
  EpisodeOptions options;
  options.max_sim_time_s = 14.0;
  const EpisodeResult r = RunEpisode(world, options);
  ASSERT_EQ(r.goals.size(), 3u);
  ASSERT_TRUE(r.goals[0].reached && r.goals[1].reached) << r.end_reason;
  ASSERT_EQ(r.goals[2].status, GoalStatus::kTimeout) << r.end_reason;

  const LegResources* previous = nullptr;
  for (const GoalMetrics& g : r.goals) {
    const LegResources& now = g.resources;
    SCOPED_TRACE("goal " + std::to_string(g.index));
    EXPECT_GT(now.rss_mib, 0.0);
    EXPECT_GE(now.peak_rss_mib, now.rss_mib);
    EXPECT_EQ(now.graph_nodes, g.graph_nodes);
    EXPECT_GT(now.graph_nodes, 0u);
    EXPECT_GT(now.graph_edges, 0u);
    EXPECT_GT(now.octree_mib, 0.0);
    EXPECT_GT(now.octree_leaves, 0u);
    EXPECT_GT(now.grid_tiles, 0u);
    // A 30 m LiDAR over open ground sees far more than the few metres driven, but never more than
    // the world's bounds.
    EXPECT_GT(now.known_area_m2, 100.0);
    EXPECT_LT(now.known_area_m2, world.bounds.Size().prod());
    if (previous != nullptr) {
      // The state only grows: the peak, the map, the graph and the records kept in memory.
      EXPECT_GE(now.peak_rss_mib, previous->peak_rss_mib);
      EXPECT_GE(now.known_area_m2, previous->known_area_m2);
      EXPECT_GE(now.octree_leaves, previous->octree_leaves);
      EXPECT_GE(now.graph_nodes, previous->graph_nodes);
      EXPECT_GT(now.trajectory_samples, previous->trajectory_samples);
      EXPECT_GT(now.plan_trace_rows, previous->plan_trace_rows);
    }
    previous = &now;
  }
  // The last leg ended with the episode: its record counts are the result's.
  EXPECT_EQ(r.goals.back().resources.trajectory_samples, r.trajectory.size());
  EXPECT_EQ(r.goals.back().resources.plan_trace_rows, r.plan_trace.size());
  EXPECT_EQ(r.goals.back().resources.graph_nodes, r.final_graph_nodes.size());
  EXPECT_EQ(r.goals.back().resources.graph_edges, r.final_graph_edges.size());

  const nlohmann::json json = nlohmann::json::parse(records::MetricsJson(r));
  for (const nlohmann::json& goal : json["goals"]) {
    ASSERT_TRUE(goal["resources"].is_object());
    for (const char* key : {"peak_rss_mib", "rss_mib", "graph_nodes", "graph_edges", "octree_mib", "octree_leaves",
                            "grid_tiles", "known_area_m2", "trajectory_samples", "plan_trace_rows"}) {
      EXPECT_TRUE(goal["resources"][key].is_number()) << key;
    }
  }
}

TEST(LegResources, ALegNeverDrivenHasNone) {
  worlds::WorldSpec world = worlds::MakeFlatWorld();
  world.goals = {Vec2(40, 0), Vec2(40, 10)};
  EpisodeOptions options;
  options.max_sim_time_s = 1.0;  // the first leg times out, the second never starts
  const EpisodeResult r = RunEpisode(world, options);
  ASSERT_EQ(r.goals[1].status, GoalStatus::kNotAttempted);
  const nlohmann::json json = nlohmann::json::parse(records::MetricsJson(r));
  EXPECT_TRUE(json["goals"][0]["resources"].is_object());
  EXPECT_TRUE(json["goals"][1]["resources"].is_null());
}

}  // namespace
}  // namespace fpas::app
