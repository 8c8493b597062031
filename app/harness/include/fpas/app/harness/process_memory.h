#pragma once
// The process's own memory, as the kernel counts it: what a long episode's per-leg resource
// figures (metrics.json goals[].resources) report. Linux only (/proc/self/status, getrusage).

namespace fpas::app {

struct ProcessMemory {
  /// Peak resident set size so far (VmHWM; getrusage's ru_maxrss where /proc is not there), MiB.
  double peak_rss_mib = 0.0;
  /// Resident set size now (VmRSS), MiB; 0 when it cannot be read.
  double rss_mib = 0.0;
};

/// Reads the figures now (a few microseconds: one small /proc read).
ProcessMemory ReadProcessMemory();

}  // namespace fpas::app
