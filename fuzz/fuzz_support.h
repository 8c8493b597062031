#pragma once
// Shared by the fuzz targets (docs/hardening.md). The readers under test take paths, so each input
// is written to files with fixed names in one scratch folder per process.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>

namespace fpas::fuzz {

/// $TMPDIR/fpas-fuzz-XXXXXX, created on first use and removed when the process exits normally.
const std::filesystem::path& ScratchDir();

/// Writes `bytes` to ScratchDir()/name (replacing it) and returns the path.
std::filesystem::path WriteScratch(const std::string& name, std::string_view bytes);

/// The input as text.
inline std::string_view Bytes(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Splits at the first `marker`: (before, after); no marker: (all, "").
/// Targets that need two files (a ROS map's YAML and its image, a MovingAI map and its .scen)
/// take them from one input this way.
std::pair<std::string_view, std::string_view> Split(std::string_view input, std::string_view marker);

/// The marker between the two files of a two-file input: a line "%%FILE%%".
inline constexpr std::string_view kFileMarker = "\n%%FILE%%\n";

}  // namespace fpas::fuzz
