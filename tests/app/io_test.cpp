#include <gtest/gtest.h>

#include <fstream>

#include "fpas/app/records/files.h"
#include "fpas/common/error.h"

namespace fpas::app {
namespace {

std::filesystem::path WriteTemp(const std::string& name, const std::string& contents) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / ("fpas_io_test_" + name);
  std::ofstream(file) << contents;
  return file;
}

std::string ErrorOf(const std::filesystem::path& file) {
  try {
    ReadPathFile(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PathFile, ReadsWaypointsWithCommentsBlanksAndCommas) {
  const Path2 path = ReadPathFile(WriteTemp("ok.txt", "# header\n0 0\n\n1.5, -2\n3\t4  # trailing\n"));
  ASSERT_EQ(path.size(), 3u);
  EXPECT_EQ(path[1], Vec2(1.5, -2));
  EXPECT_EQ(path[2], Vec2(3, 4));
}

TEST(PathFile, NamesFileAndLineOfBadInput) {
  EXPECT_NE(ErrorOf(WriteTemp("bad.txt", "0 0\n1 x\n")).find("fpas_io_test_bad.txt:2: 'x' is not a number"), std::string::npos);
  EXPECT_NE(ErrorOf(WriteTemp("nan.txt", "0 0\nnan 1\n")).find(":2: 'nan' is not finite"), std::string::npos);
  EXPECT_NE(ErrorOf(WriteTemp("three.txt", "1 2 3\n")).find(":1: expected 'x y'"), std::string::npos);
  EXPECT_NE(ErrorOf(WriteTemp("empty.txt", "# nothing\n")).find("has no waypoints"), std::string::npos);
  EXPECT_NE(ErrorOf("/nonexistent/path.txt").find("path file '/nonexistent/path.txt' does not exist"), std::string::npos);
  EXPECT_NE(ErrorOf(WriteTemp("suffix.txt", "1m 2\n")).find("'1m' is not a number"), std::string::npos);
}

TEST(Output, AtomicWriteLeavesOnlyTheFinalFile) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "fpas_io_test_out";
  std::filesystem::remove_all(dir);
  PrepareOutputDirectory(dir / "nested");
  WriteFileAtomically(dir / "nested" / "a.csv", "x\n");
  std::ifstream in(dir / "nested" / "a.csv");
  std::string content;
  std::getline(in, content);
  EXPECT_EQ(content, "x");
  EXPECT_FALSE(std::filesystem::exists(dir / "nested" / "a.csv.partial"));
  EXPECT_THROW(PrepareOutputDirectory("/proc/fpas-cannot-create"), InputError);
}

TEST(Output, TrajectoryCsvHasHeaderAndRows) {
  const std::string csv = TrajectoryCsv({{0.5, Vec3(1, 2, 3), 0.25, -1.0}});
  EXPECT_EQ(csv, "t,x,y,z,yaw,speed\n0.5,1,2,3,0.25,-1\n");
}

}  // namespace
}  // namespace fpas::app
