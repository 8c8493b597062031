#include "fpas/common/input_file.h"

#include "fpas/common/error.h"
#include "fpas/common/output_file.h"

namespace fpas {

std::string InputFileProblem(const std::filesystem::path& file) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(file, error);  // follows links
  if (status.type() == std::filesystem::file_type::not_found) return "does not exist";
  if (error) return "cannot be resolved: " + error.message();  // a link loop, a name too long
  if (status.type() != std::filesystem::file_type::regular) return "is " + FileKindName(status.type()) + ", not a regular file";
  return {};
}

void CheckInputFile(const std::filesystem::path& file, const std::string& what) {
  const std::string problem = InputFileProblem(file);
  if (!problem.empty()) throw InputError(what + " '" + file.string() + "' " + problem);
}

}  // namespace fpas
