#pragma once
// An options struct's field list (fpas/common/fields.h) as JSON and back: run.json's "options"
// object is written and read by these, so every field a struct declares is recorded, and reading
// checks each value's type and range and refuses unknown keys.

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>

#include "fpas/common/error.h"
#include "fpas/common/fields.h"

namespace fpas::app::records {

namespace options_json_detail {

class Writer {
 public:
  explicit Writer(nlohmann::ordered_json& out) : out_(out) {}
  template <class T>
  void operator()(const FieldInfo& info, T& field) {
    if constexpr (NamedEnum<T>) {
      out_[std::string(info.key)] = std::string(EnumName(field));
    } else if constexpr (std::is_floating_point_v<T>) {
      if (std::isfinite(field)) {
        out_[std::string(info.key)] = field;
      } else {
        out_[std::string(info.key)] = FormatFieldValue(field);  // "inf", "-inf" (JSON has no infinity)
      }
    } else {
      out_[std::string(info.key)] = field;
    }
  }
  template <class S>
  void Section(std::string_view name, S& section) {
    nlohmann::ordered_json inner = nlohmann::ordered_json::object();
    Writer writer(inner);
    section.VisitFields(writer);
    out_[std::string(name)] = std::move(inner);
  }

 private:
  nlohmann::ordered_json& out_;
};

class Reader {
 public:
  Reader(const nlohmann::json& in, std::string source, std::string prefix)
      : in_(in), source_(std::move(source)), prefix_(std::move(prefix)) {}

  template <class T>
  void operator()(const FieldInfo& info, T& field) {
    const std::string key(info.key);
    const auto it = in_.find(key);
    if (it == in_.end()) return;  // absent: the default (a file from before the field existed)
    ++used_;
    const std::string full = prefix_ + key;
    const nlohmann::json& value = *it;
    if constexpr (std::is_same_v<T, bool>) {
      if (!value.is_boolean()) FailField(source_, full, value.dump(), "must be true or false");
      field = value.get<bool>();
    } else if constexpr (std::is_same_v<T, std::string> || NamedEnum<T>) {
      if (!value.is_string()) FailField(source_, full, value.dump(), "must be a string");
      field = ParseFieldValue<T>(info, source_, full, value.get<std::string>());
    } else if constexpr (std::is_integral_v<T>) {
      if (!value.is_number_integer()) FailField(source_, full, value.dump(), "must be a whole number");
      field = ParseFieldValue<T>(info, source_, full, value.dump());
    } else if (value.is_string() && info.infinity_allowed) {
      field = ParseFieldValue<T>(info, source_, full, value.get<std::string>());
    } else {
      if (!value.is_number()) FailField(source_, full, value.dump(), "must be a number");
      field = value.get<T>();
      CheckFieldValue(info, source_, full, field);
    }
  }
  template <class S>
  void Section(std::string_view name, S& section) {
    const auto it = in_.find(std::string(name));
    if (it == in_.end()) return;
    ++used_;
    Read(*it, section, source_, prefix_ + std::string(name) + ".");
  }

  template <class Options>
  static void Read(const nlohmann::json& in, Options& options, const std::string& source, const std::string& prefix) {
    if (!in.is_object()) FailField(source, prefix.empty() ? "options" : prefix.substr(0, prefix.size() - 1), in.dump(), "must be an object");
    Reader reader(in, source, prefix);
    options.VisitFields(reader);
    if (reader.used_ != in.size()) {
      for (const auto& [key, value] : in.items()) {
        if (!reader.Known(options, key)) FailField(source, prefix + key, value.dump(), "is not a known option");
      }
    }
  }

 private:
  /// Is `key` a field or section name of this level?
  struct KeyProbe {
    const std::string& key;
    bool found = false;
    template <class T>
    void operator()(const FieldInfo& info, T&) {
      found = found || info.key == key;
    }
    template <class S>
    void Section(std::string_view name, S&) {
      found = found || name == key;
    }
  };
  template <class Options>
  bool Known(Options& options, const std::string& key) const {
    KeyProbe probe{key};
    options.VisitFields(probe);
    return probe.found;
  }

  const nlohmann::json& in_;
  std::string source_;
  std::string prefix_;
  std::size_t used_ = 0;
};

}  // namespace options_json_detail

/// Every field of `options` as a JSON object (sections nested), enums by name.
template <class Options>
nlohmann::ordered_json OptionsToJson(Options options) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  options_json_detail::Writer writer(out);
  options.VisitFields(writer);
  return out;
}

/// Sets the fields `in` names (absent ones keep their value). InputError naming `source`, the
/// dotted key and the value for a wrong type, a value out of range or an unknown key.
template <class Options>
void OptionsFromJson(const nlohmann::json& in, Options& options, const std::string& source) {
  options_json_detail::Reader::Read(in, options, source, "");
}

}  // namespace fpas::app::records
