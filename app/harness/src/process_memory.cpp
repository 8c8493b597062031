#include "fpas/app/harness/process_memory.h"

#include <sys/resource.h>

#include <cstdio>
#include <cstring>

namespace fpas::app {

ProcessMemory ReadProcessMemory() {
  ProcessMemory memory;
  constexpr double kKibPerMib = 1024.0;
  // /proc/self/status gives both figures in kB; it is text of a few hundred bytes.
  if (std::FILE* status = std::fopen("/proc/self/status", "r")) {
    char line[256];
    while (std::fgets(line, sizeof line, status) != nullptr) {
      long kib = 0;
      if (std::strncmp(line, "VmHWM:", 6) == 0 && std::sscanf(line + 6, "%ld", &kib) == 1) {
        memory.peak_rss_mib = static_cast<double>(kib) / kKibPerMib;
      } else if (std::strncmp(line, "VmRSS:", 6) == 0 && std::sscanf(line + 6, "%ld", &kib) == 1) {
        memory.rss_mib = static_cast<double>(kib) / kKibPerMib;
      }
    }
    std::fclose(status);
  }
  if (memory.peak_rss_mib == 0.0) {
    rusage usage{};
    // ru_maxrss is in KiB on Linux.
    if (getrusage(RUSAGE_SELF, &usage) == 0) memory.peak_rss_mib = static_cast<double>(usage.ru_maxrss) / kKibPerMib;
  }
  return memory;
}

}  // namespace fpas::app
