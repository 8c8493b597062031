#pragma once
// Reading the run folder's JSON files: a whole file parsed, and typed access to one object's
// fields that names the field ("goals[2].status") when it is missing or of the wrong type. Used by
// every reader of records/ and sweep/, so all name a bad field the same way.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>

namespace fpas::app::records {

/// A field that is missing or of the wrong type; readers turn it into a problem naming the file.
struct FieldError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Typed access to the fields of one JSON object; every accessor throws FieldError naming the field.
class JsonFields {
 public:
  JsonFields(const nlohmann::json& object, std::string prefix);
  const nlohmann::json& Get(const std::string& name) const;
  bool Has(const std::string& name) const { return object_.contains(name); }
  double Number(const std::string& name) const;
  std::int64_t Integer(const std::string& name) const;
  std::uint64_t Unsigned(const std::string& name) const;
  int Int(const std::string& name) const;
  bool Bool(const std::string& name) const;
  std::string String(const std::string& name) const;
  /// The dotted name of a field of this object ("goals[2].status").
  std::string Name(const std::string& name) const { return prefix_.empty() ? name : prefix_ + "." + name; }
  /// Throws FieldError unless the object's "schema" field is `expected`.
  void CheckSchema(const char* expected) const;

 private:
  const nlohmann::json& object_;
  std::string prefix_;
};

/// 'path' in single quotes, as messages name files.
std::string Quoted(const std::filesystem::path& path);

/// Parses a whole JSON file; nullopt and *problem ("is missing", "is not valid JSON ...").
std::optional<nlohmann::json> ParseJsonFile(const std::filesystem::path& file, std::string* problem);

}  // namespace fpas::app::records
