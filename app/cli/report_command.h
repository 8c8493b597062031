#pragma once

#include "commands.h"

namespace fpas::app {

/// `fpas report`: a sweep folder merged into the paper's tables.
Command AddReportCommand(CLI::App& app);

}  // namespace fpas::app
