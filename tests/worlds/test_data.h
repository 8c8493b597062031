#pragma once
// Paths of the test data: the team's tiny files, and the AEDE data beside the project.

#include <filesystem>
#include <string>

namespace fpas::worlds::testing {

inline std::string DataFile(const std::string& name) { return std::string(FPAS_SOURCE_DIR) + "/tests/worlds/data/" + name; }
inline std::string AedeFile(const std::string& name) { return std::string(FPAS_SHARED_DIR) + "/data/aede/" + name; }

}  // namespace fpas::worlds::testing
