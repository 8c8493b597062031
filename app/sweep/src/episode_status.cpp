#include "fpas/app/sweep/episode_status.h"

#include <nlohmann/json.hpp>

#include "fpas/app/records/json_file.h"

namespace fpas::app::sweep {

using nlohmann::json;
using records::FieldError;
using records::JsonFields;
using records::ParseJsonFile;

constexpr const char* kStatusSchema = "fpas.episode-status/1";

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
    const JsonFields top(*parsed, "");
    top.CheckSchema(kStatusSchema);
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
