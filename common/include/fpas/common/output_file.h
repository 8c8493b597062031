#pragma once
// How fpas writes a file: to FILE.partial, renamed over FILE once complete, so a failed or
// interrupted write never leaves half a file under the real name. fpas replaces only what can be
// its own output, a regular file: never a directory, a device (/dev/full, /dev/null), a symbolic
// link (which would replace the link, or write through it), a fifo or a socket.

#include <filesystem>
#include <string>

namespace fpas {

/// "a directory", "a character device", ...: what a file that is not regular is, for messages.
std::string FileKindName(std::filesystem::file_type type);

/// Throws InputError naming `what` (e.g. "--out") and the file when `file`, or its FILE.partial,
/// exists and is not a regular file.
void CheckOutputFile(const std::filesystem::path& file, const std::string& what);

/// FILE.partial.
std::filesystem::path PartialPathOf(const std::filesystem::path& file);

/// Moves a finished FILE.partial onto FILE, after CheckOutputFile again (the target may have
/// changed while the file was written). On failure removes the partial file and throws.
void CommitPartialFile(const std::filesystem::path& file, const std::string& what);

/// Removes FILE.partial if it is there (every failure path calls this).
void RemovePartialFile(const std::filesystem::path& file) noexcept;

}  // namespace fpas
