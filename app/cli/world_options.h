#pragma once
// The command-line side of a worlds::WorldSource (fpas/worlds/world_source.h): every command that takes a
// world (world show / export, drive, run) adds the same importer options, so all accept every
// world alike.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

#include "fpas/worlds/world_source.h"

namespace fpas::app {

/// A seed option (--world-seed, --seed): a non-negative integer, checked as it is parsed (CLI11
/// alone would wrap "-5" to 2^64 - 5).
CLI::Option* AddSeedOption(CLI::App& cmd, const std::string& flag, std::uint64_t& seed, const std::string& help);

/// Adds --wall-height, --map-cell, --mesh-dir, --scen and --scenario-index. The world itself and --world-seed stay
/// with the command (its positional / option may already exist).
void AddWorldFileOptions(CLI::App& cmd, worlds::WorldSource& source);

}  // namespace fpas::app
