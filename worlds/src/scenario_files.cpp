// Start/goal sets that come with external maps: MovingAI .scen rows, MRPB config.txt tests.

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "fpas/common/error.h"
#include "fpas/common/input_file.h"
#include "fpas/worlds/importers.h"

namespace fpas::worlds {

namespace {

/// 'text' (built by appending: GCC 12's -Wrestrict misfires on "'" + s + "'").
std::string Quoted(const std::string& text) {
  std::string q;
  q.reserve(text.size() + 2);
  q += '\'';
  q += text;
  q += '\'';
  return q;
}

std::string At(const std::filesystem::path& file, int line) { return Quoted(file.string()) + ":" + std::to_string(line); }

}  // namespace

void ApplyScenarios(const std::vector<Scenario>& scenarios, const std::string& file, const ScenarioSelection& selection,
                    WorldSpec& world) {
  if (selection.index) {
    const std::size_t n = scenarios.size();
    if (*selection.index >= n) {
      throw InputError("scenario index " + std::to_string(*selection.index) + " is out of range: " + Quoted(file) +
                       " has " + std::to_string(n) + " scenario" + (n == 1 ? "" : "s") +
                       (n == 0 ? "" : " (indices 0.." + std::to_string(n - 1) + ")"));
    }
    const Scenario& s = scenarios[*selection.index];
    world.start = s.start;
    world.goals = {s.goal};
    return;
  }
  if (scenarios.empty()) return;  // a scenario file with no rows: the map's own start, no goals
  world.start = scenarios.front().start;
  world.goals.clear();
  for (std::size_t k = 0; k < scenarios.size() && k < selection.max_goals; ++k) world.goals.push_back(scenarios[k].goal);
}

std::vector<Scenario> ReadMrpbConfig(const std::filesystem::path& path) {
  CheckInputFile(path, "MRPB config");
  std::ifstream in(path);
  if (!in) throw InputError("MRPB config " + Quoted(path.string()) + " does not exist or cannot be read");
  static const std::array<std::string, 6> kKeys = {"initial_pose_x", "initial_pose_y", "initial_pose_a",
                                                   "goal_pose_x",    "goal_pose_y",    "goal_pose_a"};
  static const std::regex kArg(R"re(<arg\s+name\s*=\s*"([^"]*)"\s+default\s*=\s*"([^"]*)"\s*/?>)re");
  std::vector<Scenario> scenarios;
  std::array<double, 6> values{};
  std::array<bool, 6> seen{};
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    std::smatch m;
    if (!std::regex_search(line, m, kArg)) continue;
    const std::string key = m[1], text = m[2];
    std::size_t k = 0;
    while (k < kKeys.size() && kKeys[k] != key) ++k;
    if (k == kKeys.size()) {
      throw InputError(At(path, line_no) + ": unknown pose '" + key +
                       "' (expected initial_pose_x/y/a and goal_pose_x/y/a)");
    }
    if (seen[k]) throw InputError(At(path, line_no) + ": '" + key + "' again before the test above is complete");
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != text.size() || !std::isfinite(v)) {
      throw InputError(At(path, line_no) + ": '" + key + "' has the value '" + text + "', not a finite number");
    }
    values[k] = v;
    seen[k] = true;
    if (std::all_of(seen.begin(), seen.end(), [](bool b) { return b; })) {
      scenarios.push_back({Pose2{Vec2(values[0], values[1]), values[2]}, Vec2(values[3], values[4]), line_no});
      seen.fill(false);
    }
  }
  if (std::any_of(seen.begin(), seen.end(), [](bool b) { return b; })) {
    throw InputError(At(path, line_no) + ": the last test is incomplete (each needs initial_pose_x/y/a and goal_pose_x/y/a)");
  }
  return scenarios;
}

std::vector<Scenario> ReadMovingAiScenarios(const std::filesystem::path& path, int width, int height) {
  CheckInputFile(path, "MovingAI scenario");
  std::ifstream in(path);
  if (!in) throw InputError("MovingAI scenario " + Quoted(path.string()) + " does not exist or cannot be read");
  std::vector<Scenario> scenarios;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    std::istringstream ls(line);
    std::string head;
    if (!(ls >> head) || head == "version") continue;
    // bucket map width height start_x start_y goal_x goal_y optimal_length
    std::string map_name;
    int w = 0, h = 0;
    double sx, sy, gx, gy, optimal;
    if (!(ls >> map_name >> w >> h >> sx >> sy >> gx >> gy >> optimal)) {
      throw InputError(At(path, line_no) + ": expected 'bucket map width height start_x start_y goal_x goal_y optimal_length'");
    }
    if (width > 0 && (w != width || h != height)) {
      throw InputError(At(path, line_no) + ": scenario is for a " + std::to_string(w) + " x " + std::to_string(h) +
                       " map, the map is " + std::to_string(width) + " x " + std::to_string(height));
    }
    scenarios.push_back({Pose2{Vec2(sx, sy), 0.0}, Vec2(gx, gy), line_no});
  }
  return scenarios;
}

}  // namespace fpas::worlds
