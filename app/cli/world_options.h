#pragma once
// The command-line side of a worlds::WorldSource (fpas/worlds/world_source.h): every command that takes a
// world (world show / export, drive, run) adds the same importer options, so all accept every
// world alike.

#include <CLI/CLI.hpp>

#include "fpas/worlds/world_source.h"

namespace fpas::app {

/// Adds --wall-height, --map-cell, --mesh-dir and --scen. The world itself and --world-seed stay
/// with the command (its positional / option may already exist).
void AddWorldFileOptions(CLI::App& cmd, worlds::WorldSource& source);

}  // namespace fpas::app
