// Reading a sweep folder and merging its episodes into the report's tables.
#include "fpas/app/sweep/report.h"

#include "fpas/app/records/json_file.h"
#include "fpas/app/records/run_folder.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "fpas/app/sweep/paper_numbers.h"
#include "fpas/app/sweep/sweep.h"
#include "fpas/common/error.h"
#include "fpas/common/stats.h"

namespace fpas::app::sweep {

namespace {

namespace fs = std::filesystem;

/// "seed-12" -> 12; nullopt for any other name.
std::optional<std::uint64_t> SeedOfFolder(const std::string& name) {
  constexpr std::string_view kPrefix = "seed-";
  if (name.size() <= kPrefix.size() || name.compare(0, kPrefix.size(), kPrefix) != 0) return std::nullopt;
  std::uint64_t seed = 0;
  const char* begin = name.data() + kPrefix.size();
  const char* end = name.data() + name.size();
  const auto [ptr, error] = std::from_chars(begin, end, seed);
  if (error != std::errc() || ptr != end) return std::nullopt;
  return seed;
}

std::vector<fs::path> SortedSubfolders(const fs::path& dir) {
  std::vector<fs::path> folders;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    if (entry.is_directory(error)) folders.push_back(entry.path());
  }
  std::sort(folders.begin(), folders.end());
  return folders;
}

/// bench.json and the shards' bench.shard-<i>-of-<N>.json.
bool IsSweepRecordName(const std::string& name) {
  return name == "bench.json" ||
         (name.rfind("bench.shard-", 0) == 0 && name.size() > 5 && name.substr(name.size() - 5) == ".json");
}

std::optional<SweepRecord> ReadSweepRecord(const fs::path& file, std::string* problem) {
  const std::optional<nlohmann::json> parsed = records::ParseJsonFile(file, problem);  // the one JSON reader
  if (!parsed) return std::nullopt;
  try {
    const nlohmann::json& j = *parsed;
    SweepRecord r;
    r.file = file.filename().string();
    r.command = j.value("command", "");
    r.date_utc = j.value("date_utc", "");
    const nlohmann::json machine = j.value("machine", nlohmann::json::object());
    r.machine = machine.value("cpu_model", "unknown CPU") + ", " + std::to_string(machine.value("cores", 0)) + " cores";
    r.fpas_version = j.value("fpas_version", "unknown");
    return r;
  } catch (const nlohmann::json::exception& e) {
    *problem = std::string("is not a valid bench record (") + e.what() + ")";
    return std::nullopt;
  }
}

/// Where a name sorts: the default sweep's order first, then the rest alphabetically.
std::vector<std::string> InPreferredOrder(std::set<std::string> names, const std::vector<std::string>& preferred) {
  std::vector<std::string> ordered;
  for (const std::string& p : preferred) {
    if (names.erase(p) > 0) ordered.push_back(p);
  }
  ordered.insert(ordered.end(), names.begin(), names.end());
  return ordered;
}

/// The paper's "Average" processing time of an episode: the mean over goals of the per-goal means.
double EpisodePlannerTimeMs(const MetricsRecord& m) {
  std::vector<double> per_goal;
  for (const GoalRecord& g : m.goals) per_goal.push_back(g.planner_time_ms_mean);
  return Mean(per_goal);
}

/// Map insertion time per scan over the whole episode (each goal's mean weighted by its cycles).
double EpisodeMapUpdateMs(const MetricsRecord& m) {
  double total_ms = 0.0;
  int cycles = 0;
  for (const GoalRecord& g : m.goals) {
    total_ms += g.map_update_ms_mean * g.planner_cycles;
    cycles += g.planner_cycles;
  }
  return cycles > 0 ? total_ms / cycles : 0.0;
}

std::optional<double> PaperTime(const std::optional<PaperResult>& r) {
  return r ? std::optional<double>(r->planner_time_ms) : std::nullopt;
}
std::optional<double> PaperTravel(const std::optional<PaperResult>& r) {
  return r ? std::optional<double>(r->travel_distance_m) : std::nullopt;
}

}  // namespace

BenchFolder LoadBenchFolder(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError("sweep folder '" + dir.string() + "' does not exist or is not a folder");
  BenchFolder folder;
  std::vector<fs::path> files;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    if (entry.is_regular_file(error) && IsSweepRecordName(entry.path().filename().string()))
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    std::string problem;
    if (std::optional<SweepRecord> r = ReadSweepRecord(file, &problem)) {
      folder.sweeps.push_back(*r);
    } else {
      folder.problems.push_back({file.filename().string(), problem});
    }
  }

  std::size_t episode_folders = 0;
  for (const fs::path& world_dir : SortedSubfolders(dir)) {
    for (const fs::path& planner_dir : SortedSubfolders(world_dir)) {
      std::vector<std::pair<std::uint64_t, fs::path>> seeds;
      for (const fs::path& seed_dir : SortedSubfolders(planner_dir)) {
        if (const auto seed = SeedOfFolder(seed_dir.filename().string())) seeds.emplace_back(*seed, seed_dir);
      }
      std::sort(seeds.begin(), seeds.end());
      for (const auto& [seed, seed_dir] : seeds) {
        ++episode_folders;
        EpisodeEntry entry{world_dir.filename().string(), planner_dir.filename().string(), seed, std::nullopt,
                           std::nullopt};
        const std::string where = entry.world + "/" + entry.planner + "/seed-" + std::to_string(seed);
        const fs::path metrics_file = seed_dir / records::RunFiles::kMetrics;
        const fs::path status_file = seed_dir / kStatusFile;
        std::string problem;
        if (fs::exists(metrics_file)) {
          if (std::optional<MetricsRecord> m = ReadMetricsFile(metrics_file, &problem)) {
            if (m->world != entry.world || m->planner != entry.planner || m->seed != seed) {
              folder.problems.push_back({where + "/metrics.json", "records world '" + m->world + "', planner '" +
                                                                      m->planner + "', seed " +
                                                                      std::to_string(m->seed) + ", not this folder's"});
              continue;
            }
            entry.metrics = std::move(m);
            folder.episodes.push_back(std::move(entry));
          } else {
            folder.problems.push_back({where + "/metrics.json", problem});
          }
          continue;
        }
        if (!fs::exists(status_file)) {
          folder.problems.push_back(
              {where + "/metrics.json", "is missing, and no status.json (the episode has not run, or is running)"});
          continue;
        }
        const std::optional<EpisodeStatusRecord> status = ReadStatusFile(status_file, &problem);
        if (!status) {
          folder.problems.push_back({where + "/status.json", problem + " (and metrics.json is missing)"});
        } else if (status->outcome == EpisodeOutcome::kFailed) {
          entry.status = status;
          folder.episodes.push_back(std::move(entry));
        } else if (status->outcome == EpisodeOutcome::kInterrupted) {
          folder.problems.push_back(
              {where + "/metrics.json", "is missing: the episode was interrupted (resume the sweep)"});
        } else {
          folder.problems.push_back(
              {where + "/metrics.json", "is missing, though status.json says the episode completed"});
        }
      }
    }
  }
  if (episode_folders == 0) {
    throw InputError("sweep folder '" + dir.string() + "' holds no episode folder (<world>/<planner>/seed-<S>)");
  }
  return folder;
}

Summary Summarize(const std::vector<double>& values) {
  Summary s;
  s.n = values.size();
  if (values.empty()) return s;
  s.mean = Mean(values);
  s.sd = SampleStandardDeviation(values);
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  return s;
}

namespace {

/// One world's episodes, and its planners in the report's order.
struct WorldEpisodes {
  std::string world;
  std::vector<const EpisodeEntry*> entries;
  std::set<std::string> planner_names;
  std::vector<std::string> planners;
  std::size_t goal_count = 0;  ///< the most goals any episode recorded
};

WorldEpisodes CollectWorld(const BenchFolder& folder, const std::string& world) {
  WorldEpisodes w;
  w.world = world;
  for (const EpisodeEntry& e : folder.episodes) {
    if (e.world != world) continue;
    w.entries.push_back(&e);
    w.planner_names.insert(e.planner);
    if (e.metrics) w.goal_count = std::max(w.goal_count, e.metrics->goals.size());
  }
  std::vector<std::string> preferred = DefaultSweepPlanners();
  preferred.push_back("oracle");
  w.planners = InPreferredOrder(w.planner_names, preferred);
  return w;
}

/// The paper's tables: per goal, then goal 0 (the whole episode) last.
void AddPaperRows(const WorldEpisodes& w, Report* report) {
  for (std::size_t goal = 1; goal <= w.goal_count + 1; ++goal) {
    const int goal_number = goal <= w.goal_count ? static_cast<int>(goal) : 0;
    for (const std::string& planner : w.planners) {
      std::vector<double> times_ms, travels_m;
      for (const EpisodeEntry* e : w.entries) {
        if (e->planner != planner || !e->metrics) continue;
        const MetricsRecord& m = *e->metrics;
        if (goal_number > 0 && static_cast<std::size_t>(goal_number) <= m.goals.size() && m.goals[goal - 1].reached) {
          times_ms.push_back(m.goals[goal - 1].planner_time_ms_mean);
          travels_m.push_back(m.goals[goal - 1].travel_distance_m);
        } else if (goal_number == 0 && m.success) {
          times_ms.push_back(EpisodePlannerTimeMs(m));
          travels_m.push_back(m.travel_distance_m);
        }
      }
      const std::optional<PaperResult> paper = FindPaperResult(w.world, planner, goal_number);
      report->paper_rows.push_back({w.world, goal_number, planner, Summarize(times_ms), Summarize(travels_m),
                                    PaperTime(paper), PaperTravel(paper)});
    }
  }
}

/// What the paper lacks, for one planner; also counts the report's totals and lists the
/// episodes that did not reach every goal.
OutcomeRow Outcome(const WorldEpisodes& w, const std::string& planner, Report* report) {
  OutcomeRow row;
  row.world = w.world;
  row.planner = planner;
  std::vector<double> collisions, suboptimality, map_ms, wall_s, clearances;
  for (const EpisodeEntry* e : w.entries) {
    if (e->planner != planner) continue;
    ++row.episodes;
    if (!e->metrics) {
      ++row.failed_runs;
      report->unsuccessful.push_back({w.world, planner, e->seed, "run failed: " + e->status->reason});
      ++report->failed_runs;
      continue;
    }
    ++report->episodes_with_metrics;
    const MetricsRecord& m = *e->metrics;
    collisions.push_back(m.collisions);
    ++row.with_metrics;
    if (m.collisions == 0) ++row.no_contact;
    if (m.min_clearance_m) clearances.push_back(*m.min_clearance_m);
    map_ms.push_back(EpisodeMapUpdateMs(m));
    wall_s.push_back(m.wall_time_s);
    if (m.success) {
      ++row.successes;
      if (m.optimal_distance_m > 0.0) suboptimality.push_back(m.travel_distance_m / m.optimal_distance_m);
    } else {
      report->unsuccessful.push_back({w.world, planner, e->seed, m.end_reason});
    }
  }
  row.collisions = Summarize(collisions);
  row.min_clearance_n = clearances.size();
  if (!clearances.empty()) row.min_clearance_median_m = Median(clearances);
  row.suboptimality = Summarize(suboptimality);
  row.map_update_ms = Summarize(map_ms);
  row.wall_time_s = Summarize(wall_s);
  return row;
}

/// The ablation, where both variants ran: fpas-fixed against fpas over successful episodes.
void AddAblationRows(const WorldEpisodes& w, Report* report) {
  if (w.planner_names.count("fpas") == 0 || w.planner_names.count("fpas-fixed") == 0) return;
  std::map<std::string, std::vector<double>> nodes, times, travels;
  for (const EpisodeEntry* e : w.entries) {
    if (!e->metrics || !e->metrics->success) continue;
    nodes[e->planner].push_back(e->metrics->goals.back().graph_nodes);
    times[e->planner].push_back(EpisodePlannerTimeMs(*e->metrics));
    travels[e->planner].push_back(e->metrics->travel_distance_m);
  }
  // The paper's ablation has all three numbers for both variants (garage only).
  const std::optional<PaperResult> paper_fixed = FindPaperResult(w.world, "fpas-fixed", 0);
  const std::optional<PaperResult> paper_adaptive = FindPaperResult(w.world, "fpas", 0);
  const bool in_paper_ablation =
      paper_fixed && paper_adaptive && paper_fixed->graph_nodes && paper_adaptive->graph_nodes;
  auto paper = [&](const std::optional<PaperResult>& r, double PaperResult::*field) -> std::optional<double> {
    return in_paper_ablation ? std::optional<double>((*r).*field) : std::nullopt;
  };
  report->ablation_rows.push_back({w.world, "graph_nodes", Summarize(nodes["fpas-fixed"]), Summarize(nodes["fpas"]),
                                   in_paper_ablation ? paper_fixed->graph_nodes : std::nullopt,
                                   in_paper_ablation ? paper_adaptive->graph_nodes : std::nullopt});
  report->ablation_rows.push_back({w.world, "planner_time_ms", Summarize(times["fpas-fixed"]),
                                   Summarize(times["fpas"]), paper(paper_fixed, &PaperResult::planner_time_ms),
                                   paper(paper_adaptive, &PaperResult::planner_time_ms)});
  report->ablation_rows.push_back({w.world, "travel_distance_m", Summarize(travels["fpas-fixed"]),
                                   Summarize(travels["fpas"]), paper(paper_fixed, &PaperResult::travel_distance_m),
                                   paper(paper_adaptive, &PaperResult::travel_distance_m)});
}

}  // namespace

Report BuildReport(const BenchFolder& folder) {
  Report report;
  report.sweeps = folder.sweeps;
  report.problems = folder.problems;
  std::set<std::string> world_names;
  for (const EpisodeEntry& e : folder.episodes) world_names.insert(e.world);
  for (const std::string& world : InPreferredOrder(world_names, DefaultSweepWorlds())) {
    const WorldEpisodes w = CollectWorld(folder, world);
    AddPaperRows(w, &report);
    for (const std::string& planner : w.planners) report.outcome_rows.push_back(Outcome(w, planner, &report));
    AddAblationRows(w, &report);
  }
  return report;
}

}  // namespace fpas::app::sweep
