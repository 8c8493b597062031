#include "fpas/app/records/run_folder.h"

#include "fpas/app/records/files.h"
#include "fpas/app/records/json_file.h"
#include "fpas/app/records/options_json.h"
#include "fpas/app/records/version.h"
#include "fpas/common/error.h"
#include "fpas/common/output_file.h"
#include "fpas/worlds/registry.h"

namespace fpas::app::records {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;

worlds::WorldSource AbsoluteWorldSource(worlds::WorldSource source) {
  const auto absolute_if = [](std::string& path, bool is_folder) {
    std::error_code error;
    if (!path.empty() && (is_folder ? fs::is_directory(path, error) : fs::is_regular_file(path, error))) {
      path = fs::absolute(path).lexically_normal().string();
    }
  };
  absolute_if(source.world, false);
  absolute_if(source.scenario, false);
  for (std::string& d : source.mesh_dirs) absolute_if(d, true);
  return source;
}

void RunFolder::CheckRunFilesReplaceable() const {
  for (const char* name : {RunFiles::kRun, RunFiles::kMetrics, RunFiles::kTrajectory, RunFiles::kGraph,
                           RunFiles::kPlanTrace, RunFiles::kEpisodeLog}) {
    CheckOutputFile(dir_ / name, "--out");
  }
}

void RunFolder::PrepareForRun() const {
  PrepareOutputDirectory(dir_);
  for (const char* name : {RunFiles::kRun, RunFiles::kMetrics, RunFiles::kTrajectory, RunFiles::kGraph,
                           RunFiles::kPlanTrace, RunFiles::kEpisodeLog}) {
    std::error_code error;
    const fs::path file = dir_ / name;
    const fs::file_status status = fs::symlink_status(file, error);
    if (error || !fs::is_regular_file(status)) continue;  // absent, or not ours to remove
    if (!fs::remove(file, error) && error) {
      throw InputError("cannot remove the earlier run's " + Quoted(file) + ": " + error.message());
    }
  }
}

void RunFolder::WriteDescription(const RunDescription& run) const {
  const worlds::WorldSource& w = run.world;
  ordered_json goals = ordered_json::array();
  for (const Vec2& g : run.goals) goals.push_back({g.x(), g.y()});
  const ordered_json out = {{"schema", kRunSchema},
                            {"fpas_version", run.fpas_version.empty() ? FpasVersion() : run.fpas_version},
                            {"world",
                             {{"world", w.world},
                              {"world_seed", w.world_seed},
                              {"wall_height_m", w.wall_height_m},
                              {"map_cell_m", w.map_cell_m},
                              {"mesh_dirs", w.mesh_dirs},
                              {"scenario", w.scenario},
                              {"scenario_index", w.scenario_index}}},
                            {"seed", run.seed},
                            {"goals", goals},
                            {"options", OptionsToJson(run.options)}};
  WriteFileAtomically(File(RunFiles::kRun), out.dump(2) + "\n");
}

void RunFolder::WriteResult(const EpisodeResult& result) const {
  WriteFileAtomically(File(RunFiles::kMetrics), MetricsJson(result));
  WriteFileAtomically(File(RunFiles::kTrajectory), TrajectoryCsv(result.trajectory));
  WriteFileAtomically(File(RunFiles::kGraph), GraphJson(result));
  WriteFileAtomically(File(RunFiles::kPlanTrace), PlanTraceCsv(result.plan_trace));
}

namespace {

std::vector<std::string> Strings(const JsonFields& f, const std::string& name) {
  std::vector<std::string> out;
  const json& list = f.Get(name);
  if (!list.is_array()) throw FieldError("field '" + f.Name(name) + "' is not a list");
  for (const json& item : list) {
    if (!item.is_string()) throw FieldError("field '" + f.Name(name) + "' holds a non-string");
    out.push_back(item.get<std::string>());
  }
  return out;
}

RunDescription ParseDescription(const json& top_json, const std::string& source, bool with_options) {
  const JsonFields top(top_json, "");
  top.CheckSchema(kRunSchema);
  RunDescription run;
  run.fpas_version = top.String("fpas_version");
  const JsonFields w(top.Get("world"), "world");
  run.world.world = w.String("world");
  run.world.world_seed = w.Unsigned("world_seed");
  run.world.wall_height_m = w.Number("wall_height_m");
  run.world.map_cell_m = w.Number("map_cell_m");
  run.world.mesh_dirs = Strings(w, "mesh_dirs");
  run.world.scenario = w.String("scenario");
  // Absent in the run.json of an fpas before scenario indices: the map's default scenarios.
  run.world.scenario_index = w.Has("scenario_index") ? w.Integer("scenario_index") : -1;
  run.seed = top.Unsigned("seed");
  const json& goals = top.Get("goals");
  if (!goals.is_array()) throw FieldError("field 'goals' is not a list");
  for (const json& g : goals) {
    if (!g.is_array() || g.size() != 2 || !g[0].is_number() || !g[1].is_number()) throw FieldError("field 'goals' holds a goal that is not [x, y]");
    run.goals.emplace_back(g[0].get<double>(), g[1].get<double>());
  }
  if (with_options) OptionsFromJson(top.Get("options"), run.options, source + ": options");
  return run;
}

}  // namespace

std::optional<RunDescription> RunFolder::ReadDescription(bool with_options) const {
  const fs::path file = File(RunFiles::kRun);
  std::error_code error;
  if (!fs::exists(file, error)) return std::nullopt;
  std::string problem;
  const std::optional<json> parsed = ParseJsonFile(file, &problem);
  if (!parsed) throw InputError(Quoted(file) + " " + problem);
  try {
    return ParseDescription(*parsed, Quoted(file), with_options);
  } catch (const FieldError& e) {
    throw InputError(Quoted(file) + ": " + e.what());
  }
}

MetricsRecord RunFolder::ReadMetrics() const {
  std::string problem;
  std::optional<MetricsRecord> metrics = ReadMetricsFile(File(RunFiles::kMetrics), &problem);
  if (!metrics) throw InputError(Quoted(File(RunFiles::kMetrics)) + " " + problem);
  return *std::move(metrics);
}

std::vector<TrajectorySample> RunFolder::ReadTrajectory() const { return ReadTrajectoryCsv(File(RunFiles::kTrajectory)); }

worlds::WorldSpec LoadWorldOfRun(const RunFolder& folder, std::string* note) {
  // The world and goals only: a run.json from an fpas with other option keys still plots.
  if (const std::optional<RunDescription> run = folder.ReadDescription(false)) {
    worlds::WorldSpec world = worlds::LoadWorld(run->world);
    world.goals = run->goals;
    return world;
  }
  const MetricsRecord metrics = folder.ReadMetrics();
  *note = Quoted(folder.dir()) + " has no " + RunFiles::kRun + " (written by an older fpas): world '" +
          metrics.world_source + "' loaded from the current directory with default importer options";
  worlds::WorldSpec world = worlds::LoadWorldUnchecked(metrics.world_source, metrics.world_seed);
  world.goals.clear();
  for (const GoalRecord& g : metrics.goals) world.goals.push_back(g.goal_m);
  return world;
}

}  // namespace fpas::app::records
