#pragma once

#include "commands.h"

namespace fpas::app {

/// `fpas plot DIR`: PNG figures of a finished run (trajectory coloured by time, global graph).
Command AddPlotCommand(CLI::App& app);

}  // namespace fpas::app
