#include "fpas/common/input_file.h"

#include "fpas/common/error.h"
#include "fpas/common/output_file.h"

namespace fpas {

void CheckInputFile(const std::filesystem::path& file, const std::string& what) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(file, error);  // follows links
  if (status.type() == std::filesystem::file_type::not_found || (error && !std::filesystem::exists(status))) {
    throw InputError(what + " '" + file.string() + "' does not exist");
  }
  if (status.type() != std::filesystem::file_type::regular) {
    throw InputError(what + " '" + file.string() + "' is " + FileKindName(status.type()) + ", not a regular file");
  }
}

}  // namespace fpas
