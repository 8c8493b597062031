#include "fpas/app/sweep/paper_numbers.h"

#include <array>

namespace fpas::app::sweep {

namespace {

struct PaperEntry {
  const char* world;
  const char* planner;
  int goal;  ///< 0: the whole episode
  double planner_time_ms;
  double travel_distance_m;
  double graph_nodes;  ///< < 0: not given
};

// The FPAS paper (../shared/seed/000_bc8d6ed74bc5844a.txt), Section IV, on an Intel Core i9 at
// 5.2 GHz, averaged over 10 runs: Tables I (forest, 3 goals), II (tunnel, 4 goals) and III
// (garage, 2 goals): "Average processing time (ms)" and "Travel distance (m)" per goal, with the
// "Average" time and "Total" distance as goal 0; Table IV (ablation, garage): "w/o Adaptive
// Sample" (our fpas-fixed) and "Adaptively Sampled" (fpas, the same run as Table III).
// Also summarised in ../shared/reference/anchors.md, "The paper's own numbers".
// clang-format off: one line per (world, planner, goal), grouped as the paper's tables.
constexpr std::array kPaperResults = {
    //         world     planner      goal time_ms travel_m graph_nodes
    PaperEntry{"forest", "dsvp-rrt",   1,  4.61,   90.32,  -1},  // Table I
    PaperEntry{"forest", "far",        1, 48.14,   94.52,  -1},
    PaperEntry{"forest", "fpas",       1,  4.42,   92.17,  -1},
    PaperEntry{"forest", "dsvp-rrt",   2,  5.73,  229.69,  -1},
    PaperEntry{"forest", "far",        2, 83.75,  149.07,  -1},
    PaperEntry{"forest", "fpas",       2,  2.76,  170.77,  -1},
    PaperEntry{"forest", "dsvp-rrt",   3,  6.25,  197.09,  -1},
    PaperEntry{"forest", "far",        3, 87.81,  138.53,  -1},
    PaperEntry{"forest", "fpas",       3,  2.23,  173.75,  -1},
    PaperEntry{"forest", "dsvp-rrt",   0,  5.53,  517.1,   -1},
    PaperEntry{"forest", "far",        0, 73.23,  382.12,  -1},
    PaperEntry{"forest", "fpas",       0,  3.14,  436.69,  -1},

    PaperEntry{"tunnel", "dsvp-rrt",   1, 12.31,  259.48,  -1},  // Table II
    PaperEntry{"tunnel", "far",        1,  7.22,  234.89,  -1},
    PaperEntry{"tunnel", "fpas",       1, 14.52,  259.65,  -1},
    PaperEntry{"tunnel", "dsvp-rrt",   2, 11.42,  310.79,  -1},
    PaperEntry{"tunnel", "far",        2, 10.56,  309.26,  -1},
    PaperEntry{"tunnel", "fpas",       2, 11.25,  306.07,  -1},
    PaperEntry{"tunnel", "dsvp-rrt",   3, 16.05,  686.41,  -1},
    PaperEntry{"tunnel", "far",        3, 12.67,  644.49,  -1},
    PaperEntry{"tunnel", "fpas",       3, 11.23,  619.38,  -1},
    PaperEntry{"tunnel", "dsvp-rrt",   4, 14.50,  385.87,  -1},
    PaperEntry{"tunnel", "far",        4, 10.58,  247.59,  -1},
    PaperEntry{"tunnel", "fpas",       4, 11.86,  310.31,  -1},
    PaperEntry{"tunnel", "dsvp-rrt",   0, 13.57, 1642.55,  -1},
    PaperEntry{"tunnel", "far",        0, 10.26, 1436.23,  -1},
    PaperEntry{"tunnel", "fpas",       0, 12.22, 1495.41,  -1},

    PaperEntry{"garage", "dsvp-rrt",   1,  7.57,  175.13,  -1},  // Table III
    PaperEntry{"garage", "far",        1, 18.49,  177.32,  -1},
    PaperEntry{"garage", "fpas",       1,  5.35,  165.52,  -1},
    PaperEntry{"garage", "dsvp-rrt",   2,  8.94,  470.52,  -1},
    PaperEntry{"garage", "far",        2, 28.42,  811.63,  -1},
    PaperEntry{"garage", "fpas",       2,  4.96,  353.43,  -1},
    PaperEntry{"garage", "dsvp-rrt",   0,  8.26,  645.65,  -1},
    PaperEntry{"garage", "far",        0, 23.46,  988.95,  -1},
    PaperEntry{"garage", "fpas",       0,  5.16,  518.95, 1839},  // and Table IV, adaptively sampled
    PaperEntry{"garage", "fpas-fixed", 0,  7.01,  496.39, 2633},  // Table IV, w/o adaptive sampling
};
// clang-format on

}  // namespace

std::optional<PaperResult> FindPaperResult(const std::string& world, const std::string& planner, int goal) {
  // fpas-paper is our FPAS with Alg. 1 exactly as printed: the paper's FPAS rows are its reference.
  const std::string paper_planner = planner == "fpas-paper" ? "fpas" : planner;
  for (const PaperEntry& e : kPaperResults) {
    if (world == e.world && paper_planner == e.planner && goal == e.goal) {
      PaperResult r{e.planner_time_ms, e.travel_distance_m, std::nullopt};
      if (e.graph_nodes >= 0) r.graph_nodes = e.graph_nodes;
      return r;
    }
  }
  return std::nullopt;
}

}  // namespace fpas::app::sweep
