#pragma once

#include "commands.h"

namespace fpas::app {

/// `fpas bench`: every (world, planner, seed) episode as its own `fpas run` process.
Command AddBenchCommand(CLI::App& app);

}  // namespace fpas::app
