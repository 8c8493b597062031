#include "fpas/app/records/version.h"

#include "fpas_git_describe.h"  // generated at build time (cmake/FpasGitDescribe.cmake)

namespace fpas::app::records {

std::string FpasVersion() {
  const std::string git = FPAS_GIT_DESCRIBE;
  return std::string(FPAS_VERSION) + (git.empty() ? "" : " (git " + git + ")");
}

}  // namespace fpas::app::records
