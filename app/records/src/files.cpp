#include "fpas/app/records/files.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

#include "fpas/common/error.h"
#include "fpas/common/input_file.h"
#include "fpas/common/output_file.h"

namespace fpas::app {

Path2 ReadPathFile(const std::filesystem::path& file) {
  CheckInputFile(file, "path file");
  std::ifstream in(file);
  if (!in) throw InputError("cannot read path file '" + file.string() + "'");
  Path2 path;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::size_t comment = line.find('#');
    std::string content = line.substr(0, comment);
    for (char& c : content) {
      if (c == ',' || c == '\t' || c == '\r') c = ' ';
    }
    std::istringstream fields(content);
    std::vector<std::string> tokens;
    for (std::string token; fields >> token;) tokens.push_back(token);
    if (tokens.empty()) continue;
    const std::string where = file.string() + ":" + std::to_string(line_number) + ": ";
    if (tokens.size() != 2) throw InputError(where + "expected 'x y', got '" + line + "'");
    double values[2];
    for (int k = 0; k < 2; ++k) {
      std::size_t used = 0;
      try {
        values[k] = std::stod(tokens[static_cast<std::size_t>(k)], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != tokens[static_cast<std::size_t>(k)].size()) {
        throw InputError(where + "'" + tokens[static_cast<std::size_t>(k)] + "' is not a number");
      }
      if (!std::isfinite(values[k])) throw InputError(where + "'" + tokens[static_cast<std::size_t>(k)] + "' is not finite");
    }
    path.emplace_back(values[0], values[1]);
  }
  if (path.empty()) throw InputError("path file '" + file.string() + "' has no waypoints");
  return path;
}

void PrepareOutputDirectory(const std::filesystem::path& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error || !std::filesystem::is_directory(directory)) {
    throw InputError("cannot create output directory '" + directory.string() + "': " +
                     (error ? error.message() : "a file of that name exists"));
  }
  const std::filesystem::path probe = directory / ".fpas-write-test";
  {
    std::ofstream out(probe);
    if (!out) throw InputError("output directory '" + directory.string() + "' is not writable");
  }
  std::filesystem::remove(probe, error);
}

void WriteFileAtomically(const std::filesystem::path& file, const std::string& contents, const std::string& what) {
  CheckOutputFile(file, what);
  const std::filesystem::path temporary = PartialPathOf(file);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      RemovePartialFile(file);
      throw InputError(what + ": cannot write '" + temporary.string() + "'");
    }
    out << contents;
    out.flush();
    if (!out) {
      out.close();
      RemovePartialFile(file);
      throw InputError(what + ": failed writing '" + temporary.string() + "' (disk full?)");
    }
  }
  CommitPartialFile(file, what);
}

std::string TrajectoryCsv(const std::vector<TrajectorySample>& trajectory) {
  std::ostringstream out;
  out.precision(9);
  out << "t,x,y,z,yaw,speed\n";
  for (const TrajectorySample& s : trajectory) {
    out << s.time_s << ',' << s.position_m.x() << ',' << s.position_m.y() << ',' << s.position_m.z() << ',' << s.yaw_rad << ','
        << s.speed_mps << '\n';
  }
  return out.str();
}

std::vector<TrajectorySample> ReadTrajectoryCsv(const std::filesystem::path& file) {
  CheckInputFile(file, "trajectory");
  std::ifstream in(file);
  if (!in) throw InputError("cannot read '" + file.string() + "'");
  std::vector<TrajectorySample> samples;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    if (++line_number == 1) {
      if (line.rfind("t,x,y,z,yaw,speed", 0) != 0) throw InputError(file.string() + ":1: not a trajectory.csv header");
      continue;
    }
    if (line.empty()) continue;
    TrajectorySample s;
    char c[5];
    std::istringstream row(line);
    if (!(row >> s.time_s >> c[0] >> s.position_m.x() >> c[1] >> s.position_m.y() >> c[2] >> s.position_m.z() >> c[3] >> s.yaw_rad >>
          c[4] >> s.speed_mps)) {
      throw InputError(file.string() + ":" + std::to_string(line_number) + ": expected six comma-separated numbers");
    }
    samples.push_back(s);
  }
  return samples;
}

}  // namespace fpas::app
