#pragma once
// The episode list of a benchmark sweep: every (world, planner, seed), in a fixed order, and the
// deterministic slice of it one shard runs. Plain data; no processes, no files.
//
// Order: worlds in the order given, then planners in the order given, then seeds 1..N, so
// episode k of `--worlds a,b --planners p,q --seeds 2` is (a,p,1) (a,p,2) (a,q,1) (a,q,2) (b,p,1) ...
// Shard i of N (0-based, 0 <= i < N) takes the episodes whose position k satisfies k % N == i.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace fpas::app::sweep {

struct SweepEpisode {
  std::string world;  ///< a built-in name, or the label of a world file or suite entry (SweepOptions::world_files)
  std::string planner;
  std::uint64_t seed = 1;
  std::size_t index = 0;  ///< 0-based position in the full (unsharded) list
  bool operator==(const SweepEpisode&) const = default;
};

struct Shard {
  std::size_t index = 0;  ///< 0-based
  std::size_t count = 1;
};

/// The default sweep (the paper's three worlds; FPAS, its baselines and the ablation).
std::vector<std::string> DefaultSweepWorlds();
std::vector<std::string> DefaultSweepPlanners();

/// names joined with the separator ("a, b, c"), for messages and command lines.
std::string JoinNames(const std::vector<std::string>& names, const std::string& separator);

/// "a,b,c" -> names, each checked against `valid`. InputError naming the option, the bad name and
/// the valid ones for an unknown name, a duplicate (it would run twice) or an empty list.
std::vector<std::string> ParseNameList(const std::string& option, const std::string& text,
                                       const std::vector<std::string>& valid);

/// "i/N" with 0 <= i < N. InputError naming --shard and the value otherwise.
Shard ParseShard(const std::string& text);

/// Every (world, planner, seed) for seeds 1..seed_count, in the documented order.
std::vector<SweepEpisode> MakeEpisodeList(const std::vector<std::string>& worlds,
                                          const std::vector<std::string>& planners, int seed_count);

/// The episodes of one shard (position % count == index), in list order.
std::vector<SweepEpisode> SelectShard(const std::vector<SweepEpisode>& episodes, const Shard& shard);

/// DIR/<world>/<planner>/seed-<S>: the fixed layout every tool reads (report, plots).
std::filesystem::path EpisodeDirectory(const std::filesystem::path& sweep_dir, const SweepEpisode& episode);

/// The shortest text that reads back as the same number ("600", "0.5"): how the sweep writes
/// numbers into command lines.
std::string NumberArgument(double value);

/// "forest/fpas/seed-3": how logs and messages name an episode.
std::string EpisodeLabel(const SweepEpisode& episode);

}  // namespace fpas::app::sweep
