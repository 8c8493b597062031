#include "fpas/app/sweep/sweep.h"

#include <algorithm>
#include <charconv>
#include <sstream>

#include "fpas/common/error.h"

namespace fpas::app::sweep {

namespace {

/// A whole non-negative decimal number, nothing else (no sign, no spaces).
bool ParseCount(const std::string& text, std::size_t* value) {
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, *value);
  return error == std::errc() && ptr == end;
}

}  // namespace

std::string JoinNames(const std::vector<std::string>& names, const std::string& separator) {
  std::string joined;
  for (const std::string& n : names) joined += (joined.empty() ? "" : separator) + n;
  return joined;
}

std::vector<std::string> DefaultSweepWorlds() { return {"forest", "tunnel", "garage"}; }

std::vector<std::string> DefaultSweepPlanners() { return {"fpas", "fpas-paper", "dsvp-rrt", "far", "grid", "fpas-fixed"}; }

std::vector<std::string> ParseNameList(const std::string& option, const std::string& text,
                                       const std::vector<std::string>& valid) {
  std::vector<std::string> names;
  std::stringstream items(text);
  for (std::string name; std::getline(items, name, ',');) {
    if (name.empty()) throw InputError(option + " '" + text + "': empty name in the list");
    if (std::find(valid.begin(), valid.end(), name) == valid.end()) {
      throw InputError(option + ": unknown name '" + name + "'; valid: " + JoinNames(valid, ", "));
    }
    if (std::find(names.begin(), names.end(), name) != names.end()) {
      throw InputError(option + ": '" + name + "' is listed twice (its episodes would run twice)");
    }
    names.push_back(name);
  }
  if (names.empty()) throw InputError(option + ": give at least one name; valid: " + JoinNames(valid, ", "));
  return names;
}

Shard ParseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  Shard shard;
  if (slash == std::string::npos || !ParseCount(text.substr(0, slash), &shard.index) ||
      !ParseCount(text.substr(slash + 1), &shard.count)) {
    throw InputError("--shard '" + text + "' is not 'i/N' (two whole numbers, e.g. 0/4)");
  }
  if (shard.count == 0) throw InputError("--shard '" + text + "': N must be at least 1");
  if (shard.index >= shard.count) {
    throw InputError("--shard '" + text + "': the shard index is 0-based, so i must be 0.." +
                     std::to_string(shard.count - 1));
  }
  return shard;
}

std::vector<SweepEpisode> MakeEpisodeList(const std::vector<std::string>& worlds,
                                          const std::vector<std::string>& planners, int seed_count) {
  if (seed_count < 1) throw InputError("--seeds " + std::to_string(seed_count) + ": must be at least 1");
  std::vector<SweepEpisode> episodes;
  for (const std::string& world : worlds) {
    for (const std::string& planner : planners) {
      for (int seed = 1; seed <= seed_count; ++seed) {
        episodes.push_back({world, planner, static_cast<std::uint64_t>(seed), episodes.size()});
      }
    }
  }
  return episodes;
}

std::vector<SweepEpisode> SelectShard(const std::vector<SweepEpisode>& episodes, const Shard& shard) {
  std::vector<SweepEpisode> selected;
  for (const SweepEpisode& e : episodes) {
    if (e.index % shard.count == shard.index) selected.push_back(e);
  }
  return selected;
}

std::filesystem::path EpisodeDirectory(const std::filesystem::path& sweep_dir, const SweepEpisode& episode) {
  return sweep_dir / episode.world / episode.planner / ("seed-" + std::to_string(episode.seed));
}

std::string NumberArgument(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string EpisodeLabel(const SweepEpisode& episode) {
  return episode.world + "/" + episode.planner + "/seed-" + std::to_string(episode.seed);
}

}  // namespace fpas::app::sweep
