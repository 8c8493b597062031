#include "fpas/app/records/json_file.h"

#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <vector>

#include "fpas/common/input_file.h"

namespace fpas::app::records {

using nlohmann::json;

JsonFields::JsonFields(const json& object, std::string prefix) : object_(object), prefix_(std::move(prefix)) {
  if (!object_.is_object()) throw FieldError((prefix_.empty() ? std::string("the top level") : "'" + prefix_ + "'") + " is not an object");
}

const json& JsonFields::Get(const std::string& name) const {
  const auto it = object_.find(name);
  if (it == object_.end()) throw FieldError("field '" + Name(name) + "' is missing");
  return *it;
}

double JsonFields::Number(const std::string& name) const {
  const json& v = Get(name);
  if (!v.is_number()) throw FieldError("field '" + Name(name) + "' is not a number");
  return v.get<double>();
}

std::int64_t JsonFields::Integer(const std::string& name) const {
  const json& v = Get(name);
  if (!v.is_number_integer()) throw FieldError("field '" + Name(name) + "' is not a whole number");
  return v.get<std::int64_t>();
}

std::uint64_t JsonFields::Unsigned(const std::string& name) const {
  const json& v = Get(name);
  if (!v.is_number_integer() || (v.is_number_integer() && !v.is_number_unsigned() && v.get<std::int64_t>() < 0)) {
    throw FieldError("field '" + Name(name) + "' is not a non-negative whole number");
  }
  return v.get<std::uint64_t>();
}

int JsonFields::Int(const std::string& name) const {
  const std::int64_t v = Integer(name);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    throw FieldError("field '" + Name(name) + "' is out of range");
  }
  return static_cast<int>(v);
}

bool JsonFields::Bool(const std::string& name) const {
  const json& v = Get(name);
  if (!v.is_boolean()) throw FieldError("field '" + Name(name) + "' is not true or false");
  return v.get<bool>();
}

std::string JsonFields::String(const std::string& name) const {
  const json& v = Get(name);
  if (!v.is_string()) throw FieldError("field '" + Name(name) + "' is not a string");
  return v.get<std::string>();
}

void JsonFields::CheckSchema(const char* expected) const {
  const std::string schema = String("schema");
  if (schema != expected) throw FieldError("schema '" + schema + "' is not " + expected);
}

std::string Quoted(const std::filesystem::path& path) {
  std::string out = "'";
  out.append(path.string()).append("'");
  return out;
}

std::optional<json> ParseJsonFile(const std::filesystem::path& file, std::string* problem) {
  if (const std::string why = InputFileProblem(file); !why.empty()) {
    *problem = why == "does not exist" ? "is missing" : why;  // a fifo, a folder, a link loop: never read
    return std::nullopt;
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    *problem = "cannot be read";
    return std::nullopt;
  }
  std::stringstream text;
  text << in.rdbuf();
  // nlohmann keeps the last of two equal keys silently; an options file that sets a field twice
  // is a mistake to report, as in YAML files.
  std::vector<std::set<std::string>> keys_per_object;
  std::string duplicate;
  const json::parser_callback_t check = [&](int /*depth*/, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::object_start) keys_per_object.emplace_back();
    if (event == json::parse_event_t::object_end && !keys_per_object.empty()) keys_per_object.pop_back();
    if (event == json::parse_event_t::key && !keys_per_object.empty() && duplicate.empty() &&
        !keys_per_object.back().insert(parsed.get<std::string>()).second) {
      duplicate = parsed.get<std::string>();
    }
    return true;
  };
  try {
    json parsed = json::parse(text.str(), check);
    if (!duplicate.empty()) {
      *problem = "gives the key '" + duplicate + "' twice in one object";
      return std::nullopt;
    }
    return parsed;
  } catch (const json::parse_error& e) {
    *problem = "is not valid JSON (parse error at byte " + std::to_string(e.byte) + ")";
    return std::nullopt;
  }
}

}  // namespace fpas::app::records
