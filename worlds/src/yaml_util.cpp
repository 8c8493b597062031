#include "yaml_util.h"

#include <algorithm>
#include <unordered_map>
#include <sstream>
#include <utility>

#include "fpas/common/input_file.h"
#include "fpas/common/names.h"
#include "fpas/worlds/yaml_document.h"

namespace fpas::worlds {

namespace {

/// Walks every node once per use, refusing duplicate keys; counts nodes against kMaxYamlNodes.
class DuplicateKeyCheck {
 public:
  explicit DuplicateKeyCheck(const std::filesystem::path& path) : path_(path) {}

  void Walk(const YAML::Node& node) {
    Count();
    if (node.IsSequence()) {
      for (const YAML::Node& item : node) Walk(item);
    } else if (node.IsMap()) {
      std::unordered_map<std::string, int> first_line;  // key -> line: linear in the map's size
      for (const auto& kv : node) {
        Count();  // the key
        const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : YAML::Dump(kv.first);
        const int line = kv.first.Mark().line + 1;
        const auto [it, added] = first_line.emplace(key, line);
        if (!added) {
          throw InputError(path_.string() + ":" + std::to_string(line) + ": duplicate key '" + key +
                           "' (first given on line " + std::to_string(it->second) + ")");
        }
        Walk(kv.second);
      }
    }
  }

 private:
  void Count() {
    if (++visited_ > kMaxYamlNodes) {
      throw InputError(path_.string() + ": more than " + std::to_string(kMaxYamlNodes) +
                       " YAML nodes (keys and values; aliases counted each time they are used)");
    }
  }

  const std::filesystem::path& path_;
  std::size_t visited_ = 0;
};

}  // namespace

YAML::Node LoadYamlDocument(const std::filesystem::path& path, const std::string& what) {
  CheckInputFile(path, what);
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::ParserException& e) {
    throw InputError(path.string() + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(path.string() + ": cannot read YAML: " + e.what());
  }
  DuplicateKeyCheck(path).Walk(root);
  return root;
}

std::vector<std::string> MapKeys(const YAML::Node& map) {
  std::vector<std::string> keys;
  for (const auto& kv : map) keys.push_back(kv.first.IsScalar() ? kv.first.Scalar() : YAML::Dump(kv.first));
  return keys;
}

YamlFile::YamlFile(const std::filesystem::path& path) : path_(path), root_(LoadYamlDocument(path, "world file")) {}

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
  const std::vector<std::string> names(allowed.begin(), allowed.end());
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    if (std::find(names.begin(), names.end(), key) != names.end()) continue;
    std::string list;
    for (const std::string& a : names) list += (list.empty() ? "" : ", ") + a;
    Fail(kv.first, "unknown key '" + key + "' in " + context + DidYouMean(key, names) + " (allowed: " + list + ")");
  }
}

std::filesystem::path YamlFile::PathField(const YAML::Node& map, const char* key, const std::string& context) const {
  const std::filesystem::path p(Require<std::string>(map, key, context));
  return p.is_absolute() ? p : path_.parent_path() / p;
}

std::string Number(double value) {
  std::ostringstream os;
  os.precision(15);  // whole numbers in full (1000000000, not 1e+09), fractions without noise
  os << value;
  return os.str();
}

std::string YamlFile::Dump(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  std::string s = out.c_str();
  if (s.size() > 60) s.resize(57), s += "...";
  return s;
}

}  // namespace fpas::worlds
