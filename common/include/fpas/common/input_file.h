#pragma once
// Every file fpas reads is checked first: it exists and is a regular file (a symbolic link to
// one is fine). Reading a device or a fifo line by line (--path /dev/zero) would never end.

#include <filesystem>
#include <string>

namespace fpas {

/// Throws InputError "WHAT 'FILE' does not exist" or "... is a character device, not a regular
/// file" when the file cannot be read as one.
void CheckInputFile(const std::filesystem::path& file, const std::string& what);

}  // namespace fpas
