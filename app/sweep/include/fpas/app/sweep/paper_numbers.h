#pragma once
// The FPAS paper's own results, to print beside ours. One table, in paper_numbers.cpp.

#include <optional>
#include <string>

namespace fpas::app::sweep {

struct PaperResult {
  double planner_time_ms = 0.0;       ///< average processing time per step
  double travel_distance_m = 0.0;     ///< of the goal's leg, or the episode's total
  std::optional<double> graph_nodes;  ///< global-graph size (the ablation table only)
};

/// The paper's result for a world (forest, tunnel, garage), one of our planner names (fpas,
/// dsvp-rrt, far, fpas-fixed) and a goal (1-based; 0: the whole episode: "Average" time and
/// "Total" distance). nullopt where the paper has no number.
std::optional<PaperResult> FindPaperResult(const std::string& world, const std::string& planner, int goal);

}  // namespace fpas::app::sweep
