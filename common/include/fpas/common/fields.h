#pragma once
// Options declared once. An options struct lists its fields in one member template,
//
//   template <class Visitor> void VisitFields(Visitor& v) {
//     v(FieldInfo{"stage_dwell_m", "hold a new stage until the vehicle has moved this far (m)", 0.0}, stage_dwell_m);
//     v.Section("map", map);  // a nested options struct with VisitFields of its own
//   }
//
// and that one list drives everything that names a field: the command line (`--set
// lidar.rate_hz=10`, and named flags bound to a key), run.json (written and read back) and the
// docs table (`fpas options --markdown`),
// so a new field cannot be forgotten in one of them (the model: Drake's Serialize/DRAKE_NVP and
// MuJoCo's X-macro field lists). Each field carries its valid range, checked wherever a value
// enters (SetFieldFromText below, the JSON reader): a nonsense value is refused, never clamped.
//
// Supported field types: bool, int, std::uint64_t, double, std::string, and enums with an
// EnumNames specialization. This header depends on the standard library only, so the planner
// library can declare its fields without seeing the CLI, YAML or JSON.

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "fpas/common/error.h"

namespace fpas {

/// One field of an options struct: its name in files and on the command line (snake_case, the
/// unit in the name), a one-line description, and the valid range of a number.
struct FieldInfo {
  std::string_view key;
  std::string_view doc;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  /// An infinite value means something (e.g. "unbounded"); NaN is still refused. Files write it
  /// as the string "inf" or "-inf" (JSON has no infinity).
  bool infinity_allowed = false;
};

/// Names of an enum's values: specialize with `static constexpr std::array<std::pair<E,
/// std::string_view>, N> kNames`.
template <class E>
struct EnumNames;

template <class T>
concept NamedEnum = std::is_enum_v<T> && requires { EnumNames<T>::kNames; };

template <NamedEnum E>
std::string_view EnumName(E value) {
  for (const auto& [v, name] : EnumNames<E>::kNames) {
    if (v == value) return name;
  }
  return "?";
}

template <NamedEnum E>
std::string EnumChoices() {
  std::string out;
  for (const auto& [v, name] : EnumNames<E>::kNames) {
    if (!out.empty()) out += '|';
    out += name;
  }
  return out;
}

/// The error for a bad value: names where it came from (`source`, e.g. "--set" or
/// "run.json"), the field's full key and the value.
[[noreturn]] inline void FailField(std::string_view source, std::string_view key, std::string_view value,
                                   std::string_view why) {
  std::string message(source);
  message.append(": ").append(key).append(" = '").append(value).append("': ").append(why);
  throw InputError(message);
}

/// Range check of a number already parsed (finite, within [min, max], integral for integers).
template <class T>
void CheckFieldValue(const FieldInfo& info, std::string_view source, std::string_view key, const T& value) {
  if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
    const double x = static_cast<double>(value);
    std::ostringstream text;
    text.precision(17);
    text << value;
    if constexpr (std::is_floating_point_v<T>) {
      if (std::isnan(x) || (!std::isfinite(x) && !info.infinity_allowed)) {
        FailField(source, key, text.str(), "must be a finite number");
      }
    }
    if (x < info.min || x > info.max) {
      std::ostringstream why;
      why << "must be from " << info.min << " to " << info.max;
      FailField(source, key, text.str(), why.str());
    }
  }
}

/// Parses `text` as the field's type and checks its range. Throws InputError naming source, key
/// and value (e.g. "--set: map.key_threads = 'x': not an integer").
template <class T>
T ParseFieldValue(const FieldInfo& info, std::string_view source, std::string_view key, std::string_view text) {
  T value{};
  if constexpr (std::is_same_v<T, bool>) {
    if (text == "true" || text == "1" || text == "on") return true;
    if (text == "false" || text == "0" || text == "off") return false;
    FailField(source, key, text, "must be true or false");
  } else if constexpr (std::is_same_v<T, std::string>) {
    return std::string(text);
  } else if constexpr (NamedEnum<T>) {
    for (const auto& [v, name] : EnumNames<T>::kNames) {
      if (name == text) return v;
    }
    FailField(source, key, text, "must be one of " + EnumChoices<T>());
  } else if constexpr (std::is_integral_v<T>) {
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size()) FailField(source, key, text, "must be an integer in range");
  } else {
    static_assert(std::is_floating_point_v<T>, "unsupported field type");
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size()) FailField(source, key, text, "must be a number");
  }
  CheckFieldValue(info, source, key, value);
  return value;
}

/// The value as text, such that ParseFieldValue reads it back exactly.
template <class T>
std::string FormatFieldValue(const T& value) {
  if constexpr (std::is_same_v<T, bool>) {
    return value ? "true" : "false";
  } else if constexpr (std::is_same_v<T, std::string>) {
    return value;
  } else if constexpr (NamedEnum<T>) {
    return std::string(EnumName(value));
  } else {
    std::array<char, 64> buffer{};
    const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), end);
  }
}

namespace fields_detail {

/// Sets the field at a dotted key ("map.traversability.max_step_m").
class TextSetter {
 public:
  TextSetter(std::string_view source, std::string_view key, std::string_view text)
      : source_(source), key_(key), text_(text) {}

  template <class T>
  void operator()(const FieldInfo& info, T& field) {
    if (!found_ && key_.size() == prefix_.size() + info.key.size() && key_.starts_with(prefix_) && key_.ends_with(info.key)) {
      field = ParseFieldValue<T>(info, source_, key_, text_);
      found_ = true;
    }
  }
  template <class S>
  void Section(std::string_view name, S& section) {
    const std::string saved = prefix_;
    prefix_.append(name).append(".");
    if (key_.rfind(prefix_, 0) == 0) section.VisitFields(*this);
    prefix_ = saved;
  }
  bool found() const { return found_; }

 private:
  std::string source_, key_, text_, prefix_;
  bool found_ = false;
};

/// Calls f(full_key, info, field) for every field, depth first, in declaration order.
template <class F>
class FlatVisitor {
 public:
  explicit FlatVisitor(F& f) : f_(f) {}
  template <class T>
  void operator()(const FieldInfo& info, T& field) {
    std::string key = prefix_;
    key.append(info.key);
    f_(key, info, field);
  }
  template <class S>
  void Section(std::string_view name, S& section) {
    const std::string saved = prefix_;
    prefix_.append(name).append(".");
    section.VisitFields(*this);
    prefix_ = saved;
  }

 private:
  F& f_;
  std::string prefix_;
};

}  // namespace fields_detail

/// f(const std::string& full_key, const FieldInfo&, auto& field) for every field of `options`.
template <class Options, class F>
void ForEachField(Options& options, F&& f) {
  fields_detail::FlatVisitor<std::remove_reference_t<F>> visitor(f);
  options.VisitFields(visitor);
}

/// Checks every field's value against its declared range (finite, within [min, max]): the one
/// check of values that arrived by any path (command-line flags, files, code). Throws InputError
/// naming `source`, the dotted key and the value.
template <class Options>
void CheckAllFields(Options options, std::string_view source) {
  ForEachField(options, [&](const std::string& key, const FieldInfo& info, auto& field) { CheckFieldValue(info, source, key, field); });
}

/// Sets one field by its dotted key from text, with the range check. Returns false when no field
/// has that key (the caller names the known keys).
template <class Options>
bool SetFieldFromText(Options& options, std::string_view source, std::string_view key, std::string_view text) {
  fields_detail::TextSetter setter(source, key, text);
  options.VisitFields(setter);
  return setter.found();
}

}  // namespace fpas
