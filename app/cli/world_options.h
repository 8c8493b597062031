#pragma once
// The command-line side of a worlds::WorldSource (fpas/worlds/world_source.h): every command that takes a
// world (world show / export, drive, run) adds the same importer options, so all accept every
// world alike.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

#include "fpas/common/fields.h"
#include "fpas/worlds/world_source.h"

namespace fpas::app {

/// A seed option (--world-seed, --seed): a non-negative integer, checked as it is parsed (CLI11
/// alone would wrap "-5" to 2^64 - 5).
CLI::Option* AddSeedOption(CLI::App& cmd, const std::string& flag, std::uint64_t& seed, const std::string& help);

/// "0 to 5": a field's range for help texts.
std::string RangeText(const FieldInfo& info);

/// A number option checked against its field's range as it is parsed (ParseFieldValue): NaN,
/// infinity, a value out of range or text that is no number is exit 2 naming the flag and value.
template <class T>
CLI::Option* AddRangedOption(CLI::App& cmd, const std::string& flag, const FieldInfo& info, T& value, const std::string& help) {
  return cmd
      .add_option_function<std::string>(
          flag, [&value, flag, info](const std::string& text) { value = ParseFieldValue<T>(info, flag, info.key, text); },
          help + " (" + RangeText(info) + ")")
      ->type_name(std::is_integral_v<T> ? "INTEGER" : "NUMBER")
      ->default_str(FormatFieldValue(value));
}

/// Adds --wall-height, --map-cell, --mesh-dir, --scen and --scenario-index. The world itself and --world-seed stay
/// with the command (its positional / option may already exist).
void AddWorldFileOptions(CLI::App& cmd, worlds::WorldSource& source);

}  // namespace fpas::app
