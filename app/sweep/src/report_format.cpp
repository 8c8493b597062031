// The report as Markdown (for people and docs/results.md) and as CSV (one number per row, for plots).
#include <cmath>
#include <cstdio>
#include <sstream>

#include "fpas/app/sweep/report.h"

namespace fpas::app::sweep {

namespace {

std::string Fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

/// "3.14 ± 0.20" (n >= 2), "3.14" (n = 1), "n/a" (no episode counts).
std::string MeanAndSpread(const Summary& s, int decimals) {
  if (s.n == 0) return "n/a";
  if (s.n == 1) return Fixed(s.mean, decimals);
  return Fixed(s.mean, decimals) + " ± " + Fixed(s.sd, decimals);
}

std::string Optional(const std::optional<double>& value, int decimals) { return value ? Fixed(*value, decimals) : ""; }

std::string GoalLabel(int goal) { return goal == 0 ? "all" : std::to_string(goal); }

/// Table cells must not contain the column separator.
std::string Cell(const std::string& text) {
  std::string escaped;
  for (char c : text) {
    if (c == '|') escaped += '\\';
    escaped += c == '\n' ? ' ' : c;
  }
  return escaped;
}

std::string Percent(std::size_t part, std::size_t whole) {
  if (whole == 0) return "n/a";
  return std::to_string(part) + "/" + std::to_string(whole) + " (" +
         Fixed(100.0 * static_cast<double>(part) / static_cast<double>(whole), 0) + " %)";
}

/// Relative change of the adaptive mean over the fixed one.
std::string Change(const Summary& fixed, const Summary& adaptive) {
  if (fixed.n == 0 || adaptive.n == 0 || fixed.mean == 0.0) return "n/a";
  char text[64];
  std::snprintf(text, sizeof text, "%+.1f %%", 100.0 * (adaptive.mean - fixed.mean) / fixed.mean);
  return text;
}

struct AblationLabel {
  const char* name;
  int decimals;
};
AblationLabel LabelOf(const std::string& metric) {
  if (metric == "graph_nodes") return {"graph nodes", 0};
  if (metric == "planner_time_ms") return {"planner time (ms)", 2};
  return {"travel (m)", 2};
}

std::string CsvNumber(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

std::string CsvText(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

void CsvRow(std::ostringstream& out, const std::string& table, const std::string& world, const std::string& goal,
            const std::string& planner, const std::string& metric, const Summary& s,
            const std::optional<double>& paper) {
  out << table << ',' << CsvText(world) << ',' << goal << ',' << CsvText(planner) << ',' << metric << ',' << s.n << ',';
  if (s.n > 0)
    out << CsvNumber(s.mean) << ',' << CsvNumber(s.sd) << ',' << CsvNumber(s.min) << ',' << CsvNumber(s.max);
  else
    out << ",,,";
  out << ',' << (paper ? CsvNumber(*paper) : "") << '\n';
}

/// A count or a rate as a CSV row: n = the episodes it is out of, mean = the value.
void CsvCount(std::ostringstream& out, const OutcomeRow& r, const std::string& metric, double value) {
  out << "outcome," << CsvText(r.world) << ",all," << CsvText(r.planner) << ',' << metric << ',' << r.episodes << ','
      << CsvNumber(value) << ",,,,\n";
}

/// A number out of n as a CSV row: n = what it is out of, mean = the value.
void CsvOutOf(std::ostringstream& out, const OutcomeRow& r, const std::string& metric, std::size_t n, double value) {
  out << "outcome," << CsvText(r.world) << ",all," << CsvText(r.planner) << ',' << metric << ',' << n << ','
      << (n > 0 ? CsvNumber(value) : "") << ",,,,\n";
}

/// "k/n": episodes with no contact out of the episodes with metrics.
std::string OutOf(std::size_t part, std::size_t whole) {
  if (whole == 0) return "n/a";
  return std::to_string(part) + "/" + std::to_string(whole);
}

}  // namespace

std::string FormatMarkdown(const Report& report) {
  std::ostringstream out;
  out << "# fpas benchmark report\n\n";
  for (const SweepRecord& s : report.sweeps) {
    out << "Sweep (" << s.file << "): `" << s.command << "` on " << s.date_utc << "; " << s.machine << "; fpas "
        << s.fpas_version << ".\n\n";
  }
  out << "Episodes with metrics: " << report.episodes_with_metrics << "; failed runs: " << report.failed_runs;
  if (!report.problems.empty()) out << "; files left out: " << report.problems.size() << " (listed at the end)";
  out << ".\n\nCells are mean ± sample standard deviation over seeds; n counts the episodes in a row: "
         "those that reached the goal (\"all\": every goal). Planner time is per planning cycle; \"all\" is the "
         "mean over the goals, as the paper's \"Average\"; travel \"all\" is the episode's total.\n";

  out << "\n## Planner time per step and travel distance (the paper's Tables I-III)\n";
  std::string world;
  for (const PaperTableRow& r : report.paper_rows) {
    if (r.world != world) {
      world = r.world;
      out << "\n### " << world << "\n\n";
      out << "| goal | planner | n | planner time (ms) | paper (ms) | travel (m) | paper (m) |\n";
      out << "|---|---|---:|---:|---:|---:|---:|\n";
    }
    out << "| " << GoalLabel(r.goal) << " | " << r.planner << " | " << r.planner_time_ms.n << " | "
        << MeanAndSpread(r.planner_time_ms, 2) << " | " << Optional(r.paper_planner_time_ms, 2) << " | "
        << MeanAndSpread(r.travel_distance_m, 2) << " | " << Optional(r.paper_travel_distance_m, 2) << " |\n";
  }

  out << "\n## Success, collisions, optimality and cost (not in the paper)\n\n";
  out << "Success: episodes that reached every goal, out of all found (failed runs included). Collisions, no "
         "contact (episodes without any chassis contact, out of those with metrics), map update (per scan) and wall "
         "time: episodes with metrics. Min clearance: the median over episodes of the smallest chassis-to-obstacle "
         "distance (capped at 2 m; n/a for runs from before it was measured). Suboptimality: travel / omniscient "
         "optimum, successful episodes.\n\n";
  out << "| world | planner | success | failed runs | collisions | no contact | min clearance (m) | suboptimality | "
         "map update (ms) | wall time (s) |\n";
  out << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const OutcomeRow& r : report.outcome_rows) {
    out << "| " << r.world << " | " << r.planner << " | " << Percent(r.successes, r.episodes) << " | " << r.failed_runs
        << " | " << MeanAndSpread(r.collisions, 2) << " | " << OutOf(r.no_contact, r.with_metrics) << " | "
        << (r.min_clearance_median_m ? Fixed(*r.min_clearance_median_m, 2) : "n/a") << " | "
        << MeanAndSpread(r.suboptimality, 3) << " | " << MeanAndSpread(r.map_update_ms, 2) << " | "
        << MeanAndSpread(r.wall_time_s, 1) << " |\n";
  }

  out << "\n## Ablation: adaptive sampling (the paper's Table IV)\n\n";
  if (report.ablation_rows.empty()) {
    out << "No world has both fpas and fpas-fixed episodes.\n";
  } else {
    out << "Successful episodes; graph nodes: the global graph at the end. Change: fpas relative to fpas-fixed.\n\n";
    out << "| world | metric | fpas-fixed | fpas | change | paper fpas-fixed | paper fpas |\n";
    out << "|---|---|---:|---:|---:|---:|---:|\n";
    for (const AblationRow& r : report.ablation_rows) {
      const AblationLabel label = LabelOf(r.metric);
      out << "| " << r.world << " | " << label.name << " | " << MeanAndSpread(r.fixed, label.decimals) << " | "
          << MeanAndSpread(r.adaptive, label.decimals) << " | " << Change(r.fixed, r.adaptive) << " | "
          << Optional(r.paper_fixed, label.decimals) << " | " << Optional(r.paper_adaptive, label.decimals) << " |\n";
    }
  }

  if (!report.unsuccessful.empty()) {
    out << "\n## Unsuccessful episodes\n\n| world | planner | seed | result |\n|---|---|---:|---|\n";
    for (const UnsuccessfulEpisode& u : report.unsuccessful) {
      out << "| " << u.world << " | " << u.planner << " | " << u.seed << " | " << Cell(u.result) << " |\n";
    }
  }
  if (!report.problems.empty()) {
    out << "\n## Left out\n\n";
    for (const FolderProblem& p : report.problems) out << "- `" << p.path << "` " << p.why << "\n";
  }
  return out.str();
}

std::string FormatCsv(const Report& report) {
  std::ostringstream out;
  out << "table,world,goal,planner,metric,n,mean,sd,min,max,paper\n";
  for (const PaperTableRow& r : report.paper_rows) {
    CsvRow(out, "paper", r.world, GoalLabel(r.goal), r.planner, "planner_time_ms", r.planner_time_ms,
           r.paper_planner_time_ms);
    CsvRow(out, "paper", r.world, GoalLabel(r.goal), r.planner, "travel_distance_m", r.travel_distance_m,
           r.paper_travel_distance_m);
  }
  for (const OutcomeRow& r : report.outcome_rows) {
    CsvCount(out, r, "success_rate",
             r.episodes > 0 ? static_cast<double>(r.successes) / static_cast<double>(r.episodes) : 0.0);
    CsvCount(out, r, "failed_runs", static_cast<double>(r.failed_runs));
    CsvRow(out, "outcome", r.world, "all", r.planner, "collisions", r.collisions, std::nullopt);
    CsvOutOf(out, r, "no_contact", r.with_metrics, static_cast<double>(r.no_contact));
    CsvOutOf(out, r, "min_clearance_median_m", r.min_clearance_n, r.min_clearance_median_m.value_or(0.0));
    CsvRow(out, "outcome", r.world, "all", r.planner, "suboptimality", r.suboptimality, std::nullopt);
    CsvRow(out, "outcome", r.world, "all", r.planner, "map_update_ms", r.map_update_ms, std::nullopt);
    CsvRow(out, "outcome", r.world, "all", r.planner, "wall_time_s", r.wall_time_s, std::nullopt);
  }
  for (const AblationRow& r : report.ablation_rows) {
    CsvRow(out, "ablation", r.world, "all", "fpas-fixed", r.metric, r.fixed, r.paper_fixed);
    CsvRow(out, "ablation", r.world, "all", "fpas", r.metric, r.adaptive, r.paper_adaptive);
  }
  return out.str();
}

}  // namespace fpas::app::sweep
