// The worlds of a sweep: built-in names, world files and suite files (docs/benchmark.md).
#include "fpas/app/sweep/suite.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "fpas/app/records/json_file.h"
#include "fpas/app/sweep/sweep.h"
#include "fpas/common/error.h"
#include "fpas/common/names.h"
#include "fpas/worlds/registry.h"
#include "fpas/worlds/yaml_document.h"

namespace fpas::app::sweep {

namespace {

namespace fs = std::filesystem;

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

/// A name with no extension that is no file is a built-in name (as worlds::LoadWorld reads it).
bool IsBuiltinName(const std::string& name) {
  std::error_code error;
  return !fs::path(name).has_extension() && !fs::is_regular_file(name, error);
}

/// Why a label cannot name a folder of the sweep, or empty when it can.
std::string LabelProblem(const std::string& label, const std::vector<std::string>& builtin) {
  if (label.empty()) return "is empty";
  if (label.front() == '.' || label.front() == '-') return "must not start with '.' or '-'";
  for (const char c : label) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) {
      return "may hold only letters, digits, '-', '_' and '.'";
    }
  }
  if (label == kSweepWorldsFolder) return std::string("is the folder of the sweep's world files");
  if (Contains(builtin, label)) return "is the name of a built-in world (its folder and the paper's numbers are that world's)";
  return {};
}

/// The stem of a world file, or "<folder>-<stem>" where the stem is taken.
std::string DefaultLabel(const fs::path& file, const std::vector<std::string>& taken, const std::vector<std::string>& builtin) {
  const std::string stem = file.stem().string();
  if (!Contains(taken, stem) && LabelProblem(stem, builtin).empty()) return stem;
  return fs::absolute(file).lexically_normal().parent_path().filename().string() + "-" + stem;
}

/// The messages of one suite file: "suite.yaml:12: entries[1].scale: ...".
class SuiteReader {
 public:
  SuiteReader(fs::path file, const std::vector<std::string>& builtin) : file_(std::move(file)), builtin_(builtin) {}

  std::vector<SweepWorld> Read() {
    const YAML::Node root = worlds::LoadYamlDocument(file_, "suite file");
    if (!root.IsMap()) Fail(root, "the suite", "must be a map with 'entries' (and optionally 'description')");
    CheckKeys(root, "the suite", {"description", "entries"});
    const YAML::Node entries = root["entries"];
    if (!entries) Fail(root, "entries", "is missing: give a list of {world, label, options, scenarios}");
    if (!entries.IsSequence() || entries.size() == 0) Fail(entries, "entries", "must be a non-empty list");
    std::vector<SweepWorld> worlds;
    for (std::size_t k = 0; k < entries.size(); ++k) Entry(entries[k], "entries[" + std::to_string(k) + "]", worlds);
    return worlds;
  }

 private:
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& field, const std::string& what) const {
    const int line = node.Mark().line >= 0 ? node.Mark().line + 1 : 1;
    throw InputError(file_.string() + ":" + std::to_string(line) + ": " + field + " " + what);
  }

  void CheckKeys(const YAML::Node& map, const std::string& field, const std::vector<std::string>& allowed) const {
    for (const auto& item : map) {
      // A list or map as a key ("? [a]: 1") has no string value: as<std::string>() threw YAML::Exception.
      if (!item.first.IsScalar()) Fail(item.first, field, "has a key that is not a name (a list or map used as a key)");
      const std::string key = item.first.Scalar();
      if (!Contains(allowed, key)) {
        Fail(item.first, field,
             "has an unknown key " + records::Quoted(key) + DidYouMean(key, allowed) + " (allowed: " + JoinNames(allowed, ", ") + ")");
      }
    }
  }

  std::string Text(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) Fail(node, field, "must be a string");
    return node.Scalar();
  }

  double Positive(const YAML::Node& node, const std::string& field) const {
    double v = 0.0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, v) || !(v > 0.0) || !std::isfinite(v)) {
      Fail(node, field, "must be a positive number (value: " + YAML::Dump(node) + ")");
    }
    return v;
  }

  std::size_t Count(const YAML::Node& node, const std::string& field) const {
    const std::string text = node.IsScalar() ? node.Scalar() : std::string();
    std::size_t used = 0, v = 0;
    try {
      if (!text.empty() && std::isdigit(static_cast<unsigned char>(text.front()))) v = std::stoull(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != text.size()) {
      Fail(node, field, "must be a whole number >= 0 (value: " + YAML::Dump(node) + ")");
    }
    return v;
  }

  fs::path Resolve(const std::string& path) const {
    const fs::path p(path);
    return (p.is_absolute() ? p : file_.parent_path() / p).lexically_normal();
  }

  SuiteImporterOptions Options(const YAML::Node& o, const std::string& field, const fs::path& world) const {
    SuiteImporterOptions options;
    if (!o) return options;
    if (!o.IsMap()) Fail(o, field, "must be a map of importer options");
    CheckKeys(o, field, {"scale", "wall_height", "cell_size", "max_scenario_goals", "mesh_dirs"});
    const std::string ext = world.extension().string();
    const bool ros = (ext == ".yaml" || ext == ".yml") && worlds::IsRosMapYaml(world);
    if (o["scale"]) {
      options.scale = Positive(o["scale"], field + ".scale");
      if (!ros) Fail(o["scale"], field + ".scale", "applies to ROS maps only; " + records::Quoted(world) + " is not one");
    }
    if (o["wall_height"]) options.wall_height = Positive(o["wall_height"], field + ".wall_height");
    if (o["cell_size"]) {
      options.cell_size = Positive(o["cell_size"], field + ".cell_size");
      if (ext != ".map") Fail(o["cell_size"], field + ".cell_size", "applies to MovingAI .map files only");
    }
    if (o["max_scenario_goals"]) options.max_scenario_goals = Count(o["max_scenario_goals"], field + ".max_scenario_goals");
    if (const YAML::Node d = o["mesh_dirs"]) {
      if (!d.IsSequence()) Fail(d, field + ".mesh_dirs", "must be a list of folders");
      for (std::size_t k = 0; k < d.size(); ++k) options.mesh_dirs.push_back(Resolve(Text(d[k], field + ".mesh_dirs")).string());
    }
    return options;
  }

  /// The scenario indices of an entry ("all" or a list), each checked against the map's file.
  std::vector<std::size_t> Scenarios(const YAML::Node& s, const std::string& field, const fs::path& world,
                                     const SuiteImporterOptions& options) const {
    worlds::WorldFileOptions file_options;
    if (options.cell_size) file_options.map_cell_m = *options.cell_size;
    worlds::ScenarioFileInfo info;
    try {
      info = worlds::FindScenarios(world.string(), file_options);
    } catch (const InputError& e) {
      Fail(s, field, std::string("cannot be read: ") + e.what());
    }
    if (info.file.empty()) {
      Fail(s, field, "given, but " + records::Quoted(world) +
                         " has no scenario file (a MovingAI <map>.scen, or an MRPB config.txt beside a ROS map)");
    }
    std::vector<std::size_t> indices;
    if (s.IsScalar() && s.Scalar() == "all") {
      for (std::size_t k = 0; k < info.count; ++k) indices.push_back(k);
      return indices;
    }
    if (!s.IsSequence() || s.size() == 0) Fail(s, field, "must be 'all' or a non-empty list of scenario indices (0-based)");
    for (std::size_t k = 0; k < s.size(); ++k) {
      const std::string item = field + "[" + std::to_string(k) + "]";
      const std::size_t index = Count(s[k], item);
      if (index >= info.count) {
        Fail(s[k], item, "is scenario index " + std::to_string(index) + ", out of range: " + records::Quoted(info.file) +
                             " has " + std::to_string(info.count) + " scenarios (indices 0.." +
                             std::to_string(info.count == 0 ? 0 : info.count - 1) + ")");
      }
      if (std::find(indices.begin(), indices.end(), index) != indices.end()) {
        Fail(s[k], item, "repeats scenario index " + std::to_string(index) + " (its episodes would run twice)");
      }
      indices.push_back(index);
    }
    return indices;
  }

  void Entry(const YAML::Node& e, const std::string& field, std::vector<SweepWorld>& worlds) {
    if (!e.IsMap()) Fail(e, field, "must be a map {world, label, options, scenarios}");
    CheckKeys(e, field, {"world", "label", "options", "scenarios"});
    if (!e["world"]) Fail(e, field, "has no 'world' (a world file, relative to the suite file)");
    const std::string given = Text(e["world"], field + ".world");
    const fs::path world = Resolve(given);
    std::error_code error;
    if (!fs::is_regular_file(world, error)) {
      Fail(e["world"], field + ".world", records::Quoted(given) + " does not exist (looked for " + records::Quoted(world) + ")");
    }
    SweepWorld base;
    base.base = fs::absolute(world).lexically_normal().string();
    base.options = Options(e["options"], field + ".options", world);
    base.origin = file_.string() + ":" + std::to_string(e.Mark().line + 1);
    std::string label;
    if (e["label"]) {
      label = Text(e["label"], field + ".label");
      const std::string problem = LabelProblem(label, builtin_);
      if (!problem.empty()) Fail(e["label"], field + ".label", records::Quoted(label) + " " + problem);
    } else {
      label = DefaultLabel(world, Labels(worlds), builtin_);
    }
    const YAML::Node where = e["label"] ? e["label"] : e["world"];
    std::vector<SweepWorld> added;
    if (const YAML::Node s = e["scenarios"]) {
      for (const std::size_t index : Scenarios(s, field + ".scenarios", world, base.options)) {
        SweepWorld w = base;
        w.label = label + "-s" + std::to_string(index);
        w.scenario_index = index;
        added.push_back(w);
      }
    } else {
      base.label = label;
      added.push_back(base);
    }
    for (const SweepWorld& w : added) {
      if (Contains(Labels(worlds), w.label)) {
        Fail(where, field + ".label", "gives the label " + records::Quoted(w.label) +
                                          ", which an earlier entry has (give each entry its own 'label')");
      }
      worlds.push_back(w);
    }
  }

  fs::path file_;
  const std::vector<std::string>& builtin_;
};

}  // namespace

std::string WorldArgument(const fs::path& sweep_dir, const SweepWorld& world) {
  if (world.base.empty()) return world.label;
  return (sweep_dir / kSweepWorldsFolder / (world.label + ".yaml")).string();
}

std::string SweepWorldFileText(const SweepWorld& world) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << world.label;
  out << YAML::Key << "base" << YAML::Value << world.base;
  const SuiteImporterOptions& o = world.options;
  const bool any = o.scale || o.wall_height || o.cell_size || o.max_scenario_goals || !o.mesh_dirs.empty() ||
                   world.scenario_index;
  if (any) {
    out << YAML::Key << "base_options" << YAML::Value << YAML::BeginMap;
    out.SetDoublePrecision(17);
    if (o.scale) out << YAML::Key << "scale" << YAML::Value << *o.scale;
    if (o.wall_height) out << YAML::Key << "wall_height" << YAML::Value << *o.wall_height;
    if (o.cell_size) out << YAML::Key << "cell_size" << YAML::Value << *o.cell_size;
    if (o.max_scenario_goals) out << YAML::Key << "max_scenario_goals" << YAML::Value << *o.max_scenario_goals;
    if (world.scenario_index) out << YAML::Key << "scenario_index" << YAML::Value << *world.scenario_index;
    if (!o.mesh_dirs.empty()) out << YAML::Key << "mesh_dirs" << YAML::Value << YAML::Flow << o.mesh_dirs;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return "# Written by fpas bench (from " + world.origin + "): the world of the episodes in " + world.label + "/\n" +
         out.c_str() + "\n";
}

std::vector<SweepWorld> ParseWorldList(const std::string& text, const std::vector<std::string>& builtin) {
  std::vector<SweepWorld> worlds;
  std::stringstream items(text);
  for (std::string name; std::getline(items, name, ',');) {
    if (name.empty()) throw InputError("--worlds '" + text + "': empty name in the list");
    SweepWorld w;
    w.origin = "--worlds";
    if (IsBuiltinName(name)) {
      if (!Contains(builtin, name)) {
        throw InputError("--worlds: unknown name '" + name + "'; valid: " + JoinNames(builtin, ", ") +
                         ", or a world file (.yaml, .world, .sdf, .dae, .obj, .ply, .stl, .map)");
      }
      w.label = name;
    } else {
      std::error_code error;
      if (!fs::is_regular_file(name, error)) throw InputError("--worlds: world file '" + name + "' does not exist");
      w.base = fs::absolute(name).lexically_normal().string();
      w.label = DefaultLabel(name, Labels(worlds), builtin);
      const std::string problem = LabelProblem(w.label, builtin);
      if (!problem.empty()) {
        throw InputError("--worlds: world file '" + name + "' would be labelled '" + w.label + "', which " + problem +
                         "; give it a label in a suite file (--suite)");
      }
    }
    for (const SweepWorld& other : worlds) {
      if (other.label == w.label) {
        throw InputError("--worlds: '" + name + "' is listed twice (or its label '" + w.label +
                         "' is another's: use a suite file with labels)");
      }
    }
    worlds.push_back(w);
  }
  if (worlds.empty()) throw InputError("--worlds: give at least one name; valid: " + JoinNames(builtin, ", ") + ", or a world file");
  return worlds;
}

std::vector<SweepWorld> LoadSuite(const fs::path& suite_file, const std::vector<std::string>& builtin) {
  return SuiteReader(suite_file, builtin).Read();
}

std::vector<std::string> Labels(const std::vector<SweepWorld>& worlds) {
  std::vector<std::string> labels;
  for (const SweepWorld& w : worlds) labels.push_back(w.label);
  return labels;
}

}  // namespace fpas::app::sweep
