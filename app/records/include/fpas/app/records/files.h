#pragma once
// File input and output for the CLI: path files, CSV, and writing without half-written results.

#include <filesystem>
#include <string>
#include <vector>

#include "fpas/app/harness/drive.h"
#include "fpas/common/path.h"

namespace fpas::app {

/// Reads waypoints, one "x y" per line (whitespace or a comma between; '#' starts a comment;
/// blank lines skipped). Throws InputError with file:line for an unreadable file, an unparsable
/// line, a non-finite value, or no waypoints at all.
Path2 ReadPathFile(const std::filesystem::path& file);

/// Creates the directory if needed and checks it is writable, before any work starts.
void PrepareOutputDirectory(const std::filesystem::path& directory);

/// Writes to FILE.partial and renames it over FILE (fpas/common/output_file.h), so an interrupted
/// run never leaves a half-written file under the final name, and nothing but a regular file is
/// ever replaced. `what` names the file's role in messages (e.g. "--out").
void WriteFileAtomically(const std::filesystem::path& file, const std::string& contents,
                         const std::string& what = "output file");

/// trajectory.csv: t, x, y, z, yaw, speed (SI units, a header line).
std::string TrajectoryCsv(const std::vector<TrajectorySample>& trajectory);
/// Reads a trajectory.csv back; InputError with file:line for a malformed row.
std::vector<TrajectorySample> ReadTrajectoryCsv(const std::filesystem::path& file);

}  // namespace fpas::app
