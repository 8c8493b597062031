#pragma once

#include "commands.h"

namespace fpas::app {

/// `fpas render DIR`: films a finished run again from its episode log (docs/cli.md).
Command AddRenderCommand(CLI::App& app);

}  // namespace fpas::app
