#pragma once
// How `fpas bench` shows a sweep: a one-line progress bar on a terminal, plain log lines otherwise.

#include <cstdio>
#include <memory>

#include "fpas/app/sweep/sweep_runner.h"

namespace fpas::app {

/// "1h02m", "3m05s", "42s".
std::string FormatDuration(double seconds);

/// A progress bar redrawn in place on `terminal` (done/total, failures, running, ETA); failures
/// are printed as lines above it.
std::unique_ptr<sweep::SweepObserver> MakeProgressBar(std::FILE* terminal);
/// One line per started and finished episode, for logs and CI.
std::unique_ptr<sweep::SweepObserver> MakeProgressLog(std::FILE* log);

}  // namespace fpas::app
