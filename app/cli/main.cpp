// fpas: the command line. Each command lives in its own *_command.cpp and registers itself here.
// Exit codes: 0 success, 1 the run itself failed (e.g. a goal not reached), 2 bad input.

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>

#include "bench_command.h"
#include "commands.h"
#include "drive_command.h"
#include "option_fields.h"
#include "fpas/app/records/version.h"
#include "plot_command.h"
#include "render_command.h"
#include "report_command.h"
#include "run_command.h"
#include "fpas/common/error.h"
#include "world_command.h"

int main(int argc, char** argv) {
  CLI::App app{"fpas: frontier-based path planning with adaptive sampling, in a Bullet simulation"};
  app.set_version_flag("--version", "fpas " + fpas::app::records::FpasVersion());
  app.require_subcommand(1);

  std::vector<fpas::app::Command> commands;
  // Register commands (one line each).
  commands.push_back(fpas::app::AddRunCommand(app));
  commands.push_back(fpas::app::AddDriveCommand(app));
  commands.push_back(fpas::app::AddPlotCommand(app));
  commands.push_back(fpas::app::AddRenderCommand(app));
  commands.push_back(fpas::app::AddWorldCommand(app));
  commands.push_back(fpas::app::AddBenchCommand(app));
  commands.push_back(fpas::app::AddReportCommand(app));
  commands.push_back(fpas::app::AddOptionsCommand(app));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 uses exit code 0 for --help and a non-zero code for errors; bad arguments are 2.
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const fpas::InputError& e) {  // an option read as it is parsed (--options FILE)
    std::cerr << "fpas: error: " << e.what() << "\n";
    return 2;
  }
  try {
    for (const fpas::app::Command& command : commands) {
      if (command.subcommand->parsed()) return command.run();
    }
  } catch (const fpas::InputError& e) {
    std::cerr << "fpas: error: " << e.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the system cannot resolve (a symlink loop, a name too long, no permission) is the
    // input's fault, wherever it was met: name the path and the reason.
    std::cerr << "fpas: error: '" << e.path1().string() << "': " << e.code().message() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "fpas: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
