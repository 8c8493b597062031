#pragma once
// Every file fpas reads is checked first: it exists and is a regular file (a symbolic link to
// one is fine). Reading a device or a fifo line by line (--path /dev/zero) would never end.

#include <filesystem>
#include <string>

namespace fpas {

/// "" when the file can be read as a regular file; else what is wrong, to follow its name:
/// "does not exist", "is a character device, not a regular file", "cannot be resolved: <reason>".
std::string InputFileProblem(const std::filesystem::path& file);

/// Throws InputError "WHAT 'FILE' <InputFileProblem>" when there is a problem.
void CheckInputFile(const std::filesystem::path& file, const std::string& what);

}  // namespace fpas
