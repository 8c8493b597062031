#include "yaml_util.h"

namespace fpas::worlds {

YamlFile::YamlFile(const std::filesystem::path& path) : path_(path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError("world file '" + path.string() + "' does not exist");
  try {
    root_ = YAML::LoadFile(path.string());
  } catch (const YAML::ParserException& e) {
    throw InputError(path.string() + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(path.string() + ": cannot read YAML: " + e.what());
  }
}

std::string YamlFile::Where(const YAML::Node& node) const {
  const YAML::Mark mark = node.Mark();
  std::string where = path_.string();
  if (!mark.is_null()) where.append(1, ':').append(std::to_string(mark.line + 1));
  return where;
}

void YamlFile::Fail(const YAML::Node& node, const std::string& what) const { throw InputError(Where(node) + ": " + what); }

void YamlFile::RequireMap(const YAML::Node& node, const std::string& context) const {
  if (!node.IsMap()) Fail(node, "'" + context + "' must be a map of fields");
}

void YamlFile::CheckKeys(const YAML::Node& map, std::initializer_list<const char*> allowed, const std::string& context) const {
  RequireMap(map, context);
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    bool known = false;
    std::string list;
    for (const char* a : allowed) {
      known = known || key == a;
      if (!list.empty()) list += ", ";
      list += a;
    }
    if (!known) Fail(kv.first, "unknown key '" + key + "' in " + context + " (allowed: " + list + ")");
  }
}

std::filesystem::path YamlFile::PathField(const YAML::Node& map, const char* key, const std::string& context) const {
  const std::filesystem::path p(Require<std::string>(map, key, context));
  return p.is_absolute() ? p : path_.parent_path() / p;
}

std::string YamlFile::Dump(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  std::string s = out.c_str();
  if (s.size() > 60) s.resize(57), s += "...";
  return s;
}

}  // namespace fpas::worlds
