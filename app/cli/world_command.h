#pragma once

#include <CLI/CLI.hpp>

#include "commands.h"

namespace fpas::app {

/// `fpas world list | show | export`: the built-in worlds, a world's summary with its omniscient
/// optimal goal legs, and a top-down ground-truth picture.
Command AddWorldCommand(CLI::App& app);

}  // namespace fpas::app
