#pragma once

#include "commands.h"

namespace fpas::app {

/// `fpas drive`: follow a waypoint file in a world with the LiDAR running, no planner.
Command AddDriveCommand(CLI::App& app);

}  // namespace fpas::app
