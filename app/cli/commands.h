#pragma once
// Every fpas command registers a CLI11 subcommand and a function that runs it after parsing.

#include <CLI/CLI.hpp>

#include <functional>

namespace fpas::app {

struct Command {
  CLI::App* subcommand = nullptr;
  std::function<int()> run;  ///< returns the process exit code; throws InputError on bad input
};

}  // namespace fpas::app
