#include "fpas/app/sweep/episode_records.h"

#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace fpas::app::sweep {

namespace {

using nlohmann::json;

constexpr const char* kMetricsSchema = "fpas.metrics/1";
constexpr const char* kStatusSchema = "fpas.episode-status/1";

/// A field that is missing or of the wrong type; caught by the readers and turned into a problem.
struct FieldError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Typed access to the fields of one JSON object, naming the field ("goals[2].status") on errors.
class Fields {
 public:
  Fields(const json& object, std::string prefix) : object_(object), prefix_(std::move(prefix)) {
    if (!object_.is_object()) throw FieldError(Where() + " is not an object");
  }
  const json& Get(const std::string& name) const {
    const auto it = object_.find(name);
    if (it == object_.end()) throw FieldError("field '" + Name(name) + "' is missing");
    return *it;
  }
  double Number(const std::string& name) const {
    const json& v = Get(name);
    if (!v.is_number()) throw FieldError("field '" + Name(name) + "' is not a number");
    return v.get<double>();
  }
  std::int64_t Integer(const std::string& name) const {
    const json& v = Get(name);
    if (!v.is_number_integer()) throw FieldError("field '" + Name(name) + "' is not a whole number");
    return v.get<std::int64_t>();
  }
  std::uint64_t Unsigned(const std::string& name) const {
    const json& v = Get(name);
    if (!v.is_number_integer() || v.get<std::int64_t>() < 0)
      throw FieldError("field '" + Name(name) + "' is not a non-negative whole number");
    return v.get<std::uint64_t>();
  }
  int Int(const std::string& name) const {
    const std::int64_t v = Integer(name);
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
      throw FieldError("field '" + Name(name) + "' is out of range");
    }
    return static_cast<int>(v);
  }
  bool Bool(const std::string& name) const {
    const json& v = Get(name);
    if (!v.is_boolean()) throw FieldError("field '" + Name(name) + "' is not true or false");
    return v.get<bool>();
  }
  std::string String(const std::string& name) const {
    const json& v = Get(name);
    if (!v.is_string()) throw FieldError("field '" + Name(name) + "' is not a string");
    return v.get<std::string>();
  }
  std::string Name(const std::string& name) const { return prefix_.empty() ? name : prefix_ + "." + name; }

 private:
  std::string Where() const { return prefix_.empty() ? "the top level" : "'" + prefix_ + "'"; }
  const json& object_;
  std::string prefix_;
};

/// Parses a whole JSON file; nullopt and *problem if it cannot be read or parsed.
std::optional<json> ParseJsonFile(const std::filesystem::path& file, std::string* problem) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    *problem = std::filesystem::exists(file) ? "cannot be read" : "is missing";
    return std::nullopt;
  }
  std::stringstream text;
  text << in.rdbuf();
  try {
    return json::parse(text.str());
  } catch (const json::parse_error& e) {
    *problem = "is not valid JSON (parse error at byte " + std::to_string(e.byte) + ")";
    return std::nullopt;
  }
}

void CheckSchema(const Fields& top, const char* expected) {
  const std::string schema = top.String("schema");
  if (schema != expected) throw FieldError("schema '" + schema + "' is not " + expected);
}

GoalRecord ReadGoal(const json& object, std::size_t position) {
  const Fields f(object, "goals[" + std::to_string(position) + "]");
  GoalRecord g;
  g.index = f.Int("index");
  g.status = f.String("status");
  g.reached = f.Bool("reached");
  g.travel_distance_m = f.Number("travel_distance_m");
  g.optimal_distance_m = f.Number("optimal_distance_m");
  g.planner_time_ms_mean = f.Number("planner_time_ms_mean");
  g.map_update_ms_mean = f.Number("map_update_ms_mean");
  g.planner_cycles = f.Int("planner_cycles");
  g.graph_nodes = f.Number("graph_nodes");
  g.collisions = f.Int("collisions");
  return g;
}

}  // namespace

std::optional<MetricsRecord> ReadMetricsFile(const std::filesystem::path& file, std::string* problem) {
  const std::optional<json> parsed = ParseJsonFile(file, problem);
  if (!parsed) return std::nullopt;
  try {
    const Fields top(*parsed, "");
    CheckSchema(top, kMetricsSchema);
    MetricsRecord m;
    m.world = top.String("world");
    m.world_seed = top.Unsigned("world_seed");
    m.planner = top.String("planner");
    m.seed = top.Unsigned("seed");
    m.success = top.Bool("success");
    m.end_reason = top.String("end_reason");
    m.collisions = top.Int("collisions");
    m.travel_distance_m = top.Number("travel_distance_m");
    m.optimal_distance_m = top.Number("optimal_distance_m");
    m.sim_time_s = top.Number("sim_time_s");
    m.wall_time_s = top.Number("wall_time_s");
    const json& goals = top.Get("goals");
    if (!goals.is_array()) throw FieldError("field 'goals' is not an array");
    for (std::size_t k = 0; k < goals.size(); ++k) m.goals.push_back(ReadGoal(goals[k], k));
    if (m.goals.empty()) throw FieldError("field 'goals' is empty");
    return m;
  } catch (const FieldError& e) {
    *problem = e.what();
    return std::nullopt;
  }
}

const char* ToString(EpisodeOutcome outcome) {
  switch (outcome) {
    case EpisodeOutcome::kCompleted:
      return "completed";
    case EpisodeOutcome::kFailed:
      return "failed";
    case EpisodeOutcome::kInterrupted:
      return "interrupted";
  }
  return "failed";
}

std::string StatusJson(const EpisodeStatusRecord& s) {
  nlohmann::ordered_json j = {{"schema", kStatusSchema},
                              {"world", s.world},
                              {"world_seed", s.world_seed},
                              {"planner", s.planner},
                              {"seed", s.seed},
                              {"outcome", ToString(s.outcome)},
                              {"reason", s.reason},
                              {"exit_code", s.exit_code ? json(*s.exit_code) : json(nullptr)},
                              {"signal", s.term_signal ? json(*s.term_signal) : json(nullptr)},
                              {"timed_out", s.timed_out},
                              {"wall_time_s", s.wall_time_s},
                              {"started_utc", s.started_utc},
                              {"command", s.command}};
  return j.dump(2) + "\n";
}

std::optional<EpisodeStatusRecord> ReadStatusFile(const std::filesystem::path& file, std::string* problem) {
  const std::optional<json> parsed = ParseJsonFile(file, problem);
  if (!parsed) return std::nullopt;
  try {
    const Fields top(*parsed, "");
    CheckSchema(top, kStatusSchema);
    EpisodeStatusRecord s;
    s.world = top.String("world");
    s.world_seed = top.Unsigned("world_seed");
    s.planner = top.String("planner");
    s.seed = top.Unsigned("seed");
    const std::string outcome = top.String("outcome");
    if (outcome == "completed") {
      s.outcome = EpisodeOutcome::kCompleted;
    } else if (outcome == "failed") {
      s.outcome = EpisodeOutcome::kFailed;
    } else if (outcome == "interrupted") {
      s.outcome = EpisodeOutcome::kInterrupted;
    } else {
      throw FieldError("field 'outcome' is '" + outcome + "', not completed, failed or interrupted");
    }
    s.reason = top.String("reason");
    if (!top.Get("exit_code").is_null()) s.exit_code = top.Int("exit_code");
    if (!top.Get("signal").is_null()) s.term_signal = top.Int("signal");
    s.timed_out = top.Bool("timed_out");
    s.wall_time_s = top.Number("wall_time_s");
    s.started_utc = top.String("started_utc");
    const json& command = top.Get("command");
    if (!command.is_array()) throw FieldError("field 'command' is not an array");
    for (const json& a : command) {
      if (!a.is_string()) throw FieldError("field 'command' holds a non-string");
      s.command.push_back(a.get<std::string>());
    }
    return s;
  } catch (const FieldError& e) {
    *problem = e.what();
    return std::nullopt;
  }
}

}  // namespace fpas::app::sweep
