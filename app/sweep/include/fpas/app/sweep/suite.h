#pragma once
// The worlds of a sweep: built-in names, world files (`fpas bench --worlds a,b.yaml`) and suites
// (`fpas bench --suite FILE.yaml`: a list of world files with importer options and scenario
// indices, docs/benchmark.md). Each becomes a SweepWorld: a label, the folder name DIR/<label>/
// and the world the report groups by, and for a file the small world file fpas bench writes to
// DIR/worlds/<label>.yaml (`name: <label>`, `base:` the file, `base_options:` the importer
// options), so that every episode's metrics.json records the label as its world and `fpas plot`
// and `fpas render` find the world again from the episode's run.json.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace fpas::app::sweep {

/// Importer options of one suite entry (each unset one keeps the importer's default).
struct SuiteImporterOptions {
  std::optional<double> scale;         ///< ROS map: multiplies resolution and origin
  std::optional<double> wall_height;   ///< ROS / MovingAI map wall height [m]
  std::optional<double> cell_size;     ///< MovingAI cell size [m]
  std::optional<std::size_t> max_scenario_goals;
  std::vector<std::string> mesh_dirs;  ///< absolute
};

struct SweepWorld {
  std::string label;  ///< folder name and the report's world
  /// The world file (absolute) the label stands for; empty for a built-in world run by name.
  std::string base;
  SuiteImporterOptions options;
  std::optional<std::size_t> scenario_index;  ///< one scenario alone as a one-goal task
  std::string origin;  ///< where it was given, for bench.json: "--worlds" or "suite.yaml:12"
};

/// The folder a sweep writes its world files to (a label may not be this name).
inline constexpr const char* kSweepWorldsFolder = "worlds";

/// DIR/worlds/<label>.yaml for a file world; the built-in name itself for a built-in.
std::string WorldArgument(const std::filesystem::path& sweep_dir, const SweepWorld& world);

/// The world file fpas bench writes for a file world (YAML: name, base, base_options).
std::string SweepWorldFileText(const SweepWorld& world);

/// "forest,worlds/examples/aede-forest.yaml": built-in names (checked against `builtin`) and
/// world files (any extension `fpas run --world` reads; relative to the current directory).
/// A file's label is its stem, or "<folder>-<stem>" where the stem is a built-in name or another
/// entry's label. InputError naming --worlds and the value for an unknown name, a missing file, a
/// duplicate or an empty list.
std::vector<SweepWorld> ParseWorldList(const std::string& text, const std::vector<std::string>& builtin);

/// A suite file (format in docs/benchmark.md): one SweepWorld per (entry, scenario), in file
/// order. Paths inside are relative to the suite file. InputError naming the file, line, field
/// and value for a missing world, an unknown key, a bad value, a scenario index out of range
/// (with the count of scenarios the map's file has), a bad or repeated label.
std::vector<SweepWorld> LoadSuite(const std::filesystem::path& suite_file, const std::vector<std::string>& builtin);

/// The labels, in order.
std::vector<std::string> Labels(const std::vector<SweepWorld>& worlds);

}  // namespace fpas::app::sweep
