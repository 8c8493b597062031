#pragma once
// The command-line side of the options' field lists (fpas/common/fields.h): every field of
// EpisodeOptions is settable as `--set KEY=VALUE`, a whole options object is read with
// `--options FILE` (a run.json, or a JSON object of options), and `fpas options` lists them all
// (docs/options.md is its output).

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "commands.h"
#include "fpas/app/harness/episode.h"

namespace fpas::app {

/// Adds --options FILE (applied as it is parsed, so the other flags override it) and --set
/// KEY=VALUE (repeatable; kept in *sets for ApplyFieldSettings, which wins over every flag).
void AddFieldOptions(CLI::App& cmd, EpisodeOptions& options, std::vector<std::string>* sets);

/// A command-line flag for one field, by its key: the help is the field's doc and range, the
/// default its current value, and the value passes the field's type and range check (the flag
/// and the key are named in the error). Throws std::logic_error for a key no field has.
CLI::Option* AddFieldFlag(CLI::App& cmd, const std::string& flag, EpisodeOptions& options, const std::string& key);
/// A switch for a bool field: `on` sets it, `off` (may be empty) clears it.
void AddFieldSwitch(CLI::App& cmd, const std::string& on, const std::string& off, EpisodeOptions& options, const std::string& key);

/// Applies each "KEY=VALUE" to `options`, with the field's type and range check. InputError
/// naming the setting for a malformed one, an unknown key (with the closest known keys) or a bad
/// value.
void ApplyFieldSettings(const std::vector<std::string>& sets, EpisodeOptions& options);

/// `fpas options`: every option key with its type, default, range and meaning.
Command AddOptionsCommand(CLI::App& app);

}  // namespace fpas::app
