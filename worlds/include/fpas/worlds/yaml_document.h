#pragma once
// Every YAML file fpas reads (world files, ROS map YAMLs, bench suites) is parsed here, strictly.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <vector>

namespace fpas::worlds {

/// More YAML nodes than this (aliases counted each time they are used) is refused: no file of
/// ours is near it, and an alias bomb would otherwise expand without end.
inline constexpr std::size_t kMaxYamlNodes = 1'000'000;

/// Parses a YAML file. Throws InputError naming file:line:column for malformed YAML, and
/// file:line for a key given twice in one map (yaml-cpp keeps the first and silently drops the
/// other: a second `boxes:` would vanish) or for more than kMaxYamlNodes nodes. `what` names the
/// file's role in the messages ("world file", "suite file").
YAML::Node LoadYamlDocument(const std::filesystem::path& path, const std::string& what);

/// The keys of a YAML map, in order (for unknown-key messages).
std::vector<std::string> MapKeys(const YAML::Node& map);

}  // namespace fpas::worlds
