#pragma once

#include "commands.h"

namespace fpas::app {

/// `fpas run`: one closed-loop planner episode over the world's goal sequence.
Command AddRunCommand(CLI::App& app);

}  // namespace fpas::app
