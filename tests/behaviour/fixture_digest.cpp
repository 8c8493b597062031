// fpas_fixture_digest SWEEP_DIR: one canonical text line per file of every run in a bench folder,
// for the behaviour fixture (tests/behaviour/README.md). metrics.json appears with its wall-clock
// fields removed (they differ from run to run: `*_ms_*`, `wall_time_s`, `real_time_factor`, and
// each leg's `resources`, whose RSS figures are the process's) and the version fields removed (they differ from commit to commit); trajectory.csv and graph.json
// appear as their size and CRC-32, so a single changed bit in any row shows.

#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

bool IsUnstableKey(const std::string& key) {
  return key.find("_ms_") != std::string::npos || key.ends_with("_ms") || key == "wall_time_s" ||
         key == "real_time_factor" || key == "resources" || key.find("version") != std::string::npos;
}

void StripUnstable(nlohmann::ordered_json& json) {
  if (json.is_object()) {
    for (auto it = json.begin(); it != json.end();) {
      if (IsUnstableKey(it.key())) {
        it = json.erase(it);
      } else {
        StripUnstable(it.value());
        ++it;
      }
    }
  } else if (json.is_array()) {
    for (auto& item : json) StripUnstable(item);
  }
}

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string Checksum(const std::string& bytes) {
  const uLong crc = crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size()));
  char text[64];
  std::snprintf(text, sizeof text, "bytes=%zu crc32=%08lx", bytes.size(), static_cast<unsigned long>(crc));
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fpas_fixture_digest SWEEP_DIR\n";
    return 2;
  }
  const std::filesystem::path root = argv[1];
  std::vector<std::filesystem::path> runs;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (entry.is_regular_file() && entry.path().filename() == "metrics.json") runs.push_back(entry.path().parent_path());
  }
  std::sort(runs.begin(), runs.end());
  if (runs.empty()) {
    std::cerr << "fpas_fixture_digest: no metrics.json under " << root << "\n";
    return 1;
  }
  try {
    for (const std::filesystem::path& run : runs) {
      const std::string name = std::filesystem::relative(run, root).string();
      nlohmann::ordered_json metrics = nlohmann::ordered_json::parse(ReadFile(run / "metrics.json"));
      StripUnstable(metrics);
      std::cout << name << " metrics.json " << metrics.dump() << "\n";
      for (const char* file : {"trajectory.csv", "graph.json"}) {
        std::cout << name << " " << file << " " << Checksum(ReadFile(run / file)) << "\n";
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "fpas_fixture_digest: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
