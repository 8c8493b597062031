#include "fpas/common/output_file.h"

#include "fpas/common/error.h"

namespace fpas {

namespace fs = std::filesystem;

std::string FileKindName(fs::file_type type) {
  switch (type) {
    case fs::file_type::directory: return "a directory";
    case fs::file_type::symlink: return "a symbolic link";
    case fs::file_type::block: return "a block device";
    case fs::file_type::character: return "a character device";
    case fs::file_type::fifo: return "a fifo";
    case fs::file_type::socket: return "a socket";
    default: return "not a regular file";
  }
}

namespace {

void CheckOne(const fs::path& path, const fs::path& named, const std::string& what) {
  std::error_code error;
  const fs::file_status status = fs::symlink_status(path, error);
  if (error || status.type() == fs::file_type::not_found || status.type() == fs::file_type::regular) return;
  throw InputError(what + " '" + named.string() + "': " + (path == named ? "" : "'" + path.string() + "' ") + "is " +
                   FileKindName(status.type()) + ", not a regular file; fpas replaces only regular files (its own output)");
}

}  // namespace

fs::path PartialPathOf(const fs::path& file) {
  fs::path partial = file;
  partial += ".partial";
  return partial;
}

void CheckOutputFile(const fs::path& file, const std::string& what) {
  CheckOne(file, file, what);
  CheckOne(PartialPathOf(file), file, what);
}

void CommitPartialFile(const fs::path& file, const std::string& what) {
  const fs::path partial = PartialPathOf(file);
  try {
    CheckOne(file, file, what);
  } catch (...) {
    RemovePartialFile(file);
    throw;
  }
  std::error_code error;
  fs::rename(partial, file, error);
  if (error) {
    RemovePartialFile(file);
    throw InputError(what + ": cannot move '" + partial.string() + "' to '" + file.string() + "': " + error.message());
  }
}

void RemovePartialFile(const fs::path& file) noexcept {
  std::error_code ignored;
  const fs::path partial = PartialPathOf(file);
  if (fs::symlink_status(partial, ignored).type() == fs::file_type::regular) fs::remove(partial, ignored);
}

}  // namespace fpas
