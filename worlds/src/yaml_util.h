#pragma once
// yaml-cpp with messages users can act on: every error names file:line and the field.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <initializer_list>
#include <string>

#include "fpas/common/error.h"

namespace fpas::worlds {

/// A number as messages print it (15 significant digits: 1000000000, 0.35, 1e-09).
std::string Number(double value);

class YamlFile {
 public:
  /// Parses the file; malformed YAML throws InputError with file:line:column.
  explicit YamlFile(const std::filesystem::path& path);

  const YAML::Node& root() const { return root_; }
  const std::filesystem::path& path() const { return path_; }

  /// "file:line" of a node (1-based line).
  std::string Where(const YAML::Node& node) const;
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& what) const;

  /// Throws for any key of the map not in `allowed`, naming the key and listing the allowed ones.
  void CheckKeys(const YAML::Node& map, std::initializer_list<const char*> allowed, const std::string& context) const;
  void RequireMap(const YAML::Node& node, const std::string& context) const;

  /// The value of a key converted to T; a missing key or a wrong type throws naming the field.
  template <typename T>
  T Require(const YAML::Node& map, const char* key, const std::string& context) const {
    const YAML::Node value = map[key];
    if (!value) Fail(map, context + ": missing field '" + key + "'");
    return As<T>(value, context + "." + key);
  }
  template <typename T>
  T Get(const YAML::Node& map, const char* key, const T& fallback, const std::string& context) const {
    const YAML::Node value = map[key];
    return value ? As<T>(value, context + "." + key) : fallback;
  }
  template <typename T>
  T As(const YAML::Node& value, const std::string& field) const {
    try {
      return value.as<T>();
    } catch (const YAML::Exception&) {
      Fail(value, "field '" + field + "' has the wrong type (value: " + Dump(value) + ")");
    }
  }
  /// A path field, resolved against the file's folder when relative.
  std::filesystem::path PathField(const YAML::Node& map, const char* key, const std::string& context) const;

  /// A node as it was written, in flow style, cut to 60 characters (for "value: ..." in messages).
  static std::string Dump(const YAML::Node& node);

 private:
  std::filesystem::path path_;
  YAML::Node root_;
};

}  // namespace fpas::worlds
