#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "fpas/common/fields.h"
#include "fpas/common/geometry.h"
#include "fpas/common/names.h"
#include "fpas/common/output_file.h"
#include "fpas/common/path.h"
#include "fpas/common/rng.h"
#include "fpas/common/stats.h"

namespace fpas {
namespace {

TEST(Geometry, WrapAngleMapsIntoHalfOpenInterval) {
  EXPECT_NEAR(WrapAngle(0.5), 0.5, 1e-12);
  EXPECT_NEAR(WrapAngle(2.0 * kPi + 0.25), 0.25, 1e-12);
  EXPECT_NEAR(WrapAngle(-2.0 * kPi - 0.25), -0.25, 1e-12);
  EXPECT_NEAR(WrapAngle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(3.0 * kPi), kPi, 1e-9);
}

TEST(Geometry, ProjectOntoSegmentClampsToEnds) {
  const Vec2 a(0, 0), b(10, 0);
  EXPECT_DOUBLE_EQ(ProjectOntoSegment(Vec2(5, 3), a, b), 0.5);
  EXPECT_DOUBLE_EQ(ProjectOntoSegment(Vec2(-5, 3), a, b), 0.0);
  EXPECT_DOUBLE_EQ(ProjectOntoSegment(Vec2(15, -3), a, b), 1.0);
  EXPECT_DOUBLE_EQ(ProjectOntoSegment(Vec2(1, 1), a, a), 0.0);
}

TEST(Geometry, YawOfRotationAboutZ) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(YawOf(R), 0.7, 1e-12);
}

TEST(Stats, MedianMeanRms) {
  EXPECT_DOUBLE_EQ(Median({3, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(Median({4, 1, 3, 2}), 2.5);
  EXPECT_DOUBLE_EQ(Median({}), 0.0);
  EXPECT_DOUBLE_EQ(Mean({1, 2, 3, 6}), 3.0);
  EXPECT_DOUBLE_EQ(Rms({3, -4}), std::sqrt(12.5));
  EXPECT_DOUBLE_EQ(MaxAbs({1, -7, 3}), 7.0);
}

TEST(Stats, SampleStandardDeviationUsesNMinusOne) {
  // Values 2, 4, 4, 4, 5, 5, 7, 9: squared deviations from the mean 5 sum to 32; 32 / 7.
  EXPECT_DOUBLE_EQ(SampleStandardDeviation({2, 4, 4, 4, 5, 5, 7, 9}), std::sqrt(32.0 / 7.0));
  EXPECT_DOUBLE_EQ(SampleStandardDeviation({3, 5}), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(SampleStandardDeviation({42}), 0.0);
  EXPECT_DOUBLE_EQ(SampleStandardDeviation({}), 0.0);
}

TEST(Path, LengthSumsSegments) {
  EXPECT_DOUBLE_EQ(PathLength({Vec2(0, 0), Vec2(3, 4), Vec2(3, 10)}), 11.0);
  EXPECT_DOUBLE_EQ(PathLength({Vec2(1, 1)}), 0.0);
}

TEST(Rng, SameSeedSameSequenceDifferentSeedDifferent) {
  Rng a(42), b(42), c(43);
  bool any_difference = false;
  for (int i = 0; i < 100; ++i) {
    const double va = a.Uniform(0, 1);
    EXPECT_EQ(va, b.Uniform(0, 1));
    any_difference |= va != c.Uniform(0, 1);
  }
  EXPECT_TRUE(any_difference);
}

}  // namespace
}  // namespace fpas

// ---- Options declared once (fields.h) ----
namespace fpas::fields_test {

enum class Shade { kLight, kDark };

struct Inner {
  double radius_m = 0.5;
  int threads = 1;
  template <class V>
  void VisitFields(V& v) {
    v(FieldInfo{"radius_m", "a radius", 0.0, 10.0}, radius_m);
    v(FieldInfo{"threads", "a count", 1, 64}, threads);
  }
};

struct Outer {
  bool enabled = false;
  Shade shade = Shade::kLight;
  std::uint64_t seed = 1;
  Inner inner;
  template <class V>
  void VisitFields(V& v) {
    v(FieldInfo{"enabled", "on or off"}, enabled);
    v(FieldInfo{"shade", "light or dark"}, shade);
    v(FieldInfo{"seed", "a seed"}, seed);
    v.Section("inner", inner);
  }
};

}  // namespace fpas::fields_test

template <>
struct fpas::EnumNames<fpas::fields_test::Shade> {
  static constexpr std::array<std::pair<fpas::fields_test::Shade, std::string_view>, 2> kNames{
      {{fpas::fields_test::Shade::kLight, "light"}, {fpas::fields_test::Shade::kDark, "dark"}}};
};

namespace fpas {
namespace {

TEST(Fields, ListsEveryFieldWithItsDottedKeyInOrder) {
  fields_test::Outer options;
  std::vector<std::string> keys;
  ForEachField(options, [&](const std::string& key, const FieldInfo&, auto&) { keys.push_back(key); });
  EXPECT_EQ(keys, (std::vector<std::string>{"enabled", "shade", "seed", "inner.radius_m", "inner.threads"}));
}

TEST(Fields, SetsFromTextAndRefusesNonsenseNamingKeyAndValue) {
  fields_test::Outer options;
  EXPECT_TRUE(SetFieldFromText(options, "--set", "inner.radius_m", "2.5"));
  EXPECT_TRUE(SetFieldFromText(options, "--set", "shade", "dark"));
  EXPECT_TRUE(SetFieldFromText(options, "--set", "enabled", "true"));
  EXPECT_EQ(options.inner.radius_m, 2.5);
  EXPECT_EQ(options.shade, fields_test::Shade::kDark);
  EXPECT_TRUE(options.enabled);
  EXPECT_FALSE(SetFieldFromText(options, "--set", "inner.colour", "1"));
  const auto error_of = [&](const char* key, const char* text) -> std::string {
    try {
      SetFieldFromText(options, "--set", key, text);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(error_of("inner.radius_m", "nan"), "--set: inner.radius_m = 'nan': must be a finite number");
  EXPECT_EQ(error_of("inner.radius_m", "11"), "--set: inner.radius_m = '11': must be from 0 to 10");
  EXPECT_EQ(error_of("inner.threads", "100000"), "--set: inner.threads = '100000': must be from 1 to 64");
  EXPECT_EQ(error_of("inner.threads", "2.5"), "--set: inner.threads = '2.5': must be an integer in range");
  EXPECT_EQ(error_of("seed", "-5"), "--set: seed = '-5': must be an integer in range");
  EXPECT_EQ(error_of("shade", "grey"), "--set: shade = 'grey': must be one of light|dark");
  EXPECT_EQ(options.inner.radius_m, 2.5);  // a refused value leaves the field as it was
}

TEST(Fields, FormatReadsBackExactly) {
  const double third = 1.0 / 3.0;
  EXPECT_EQ(ParseFieldValue<double>(FieldInfo{"x", ""}, "t", "x", FormatFieldValue(third)), third);
  EXPECT_EQ(FormatFieldValue(fields_test::Shade::kDark), "dark");
  EXPECT_EQ(FormatFieldValue(true), "true");
}

TEST(Names, DidYouMeanOffersOnlyANearName) {
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(EditDistance("", "abc"), 3u);
  EXPECT_EQ(EditDistance("lable", "label"), 1u);  // a swap of neighbours is one typo
  const std::vector<std::string> keys = {"boxes", "cylinders", "meshes", "goals"};
  EXPECT_EQ(LikelyMeant("cylindres", keys), "cylinders");
  EXPECT_EQ(LikelyMeant("goal", keys), "goals");
  EXPECT_EQ(LikelyMeant("terrain", keys), "");  // nothing close: no guess
  EXPECT_EQ(DidYouMean("boxs", keys), " (did you mean 'boxes'?)");
  EXPECT_EQ(DidYouMean("zzz", keys), "");
}

class OutputFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("fpas_output_file_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string ErrorOf(const std::filesystem::path& file) {
    try {
      CheckOutputFile(file, "--out");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  std::filesystem::path dir_;
};

TEST_F(OutputFileTest, OnlyRegularFilesAreReplaced) {
  EXPECT_EQ(ErrorOf(dir_ / "new.md"), "");
  std::ofstream(dir_ / "old.md") << "x";
  EXPECT_EQ(ErrorOf(dir_ / "old.md"), "");
  std::filesystem::create_directory(dir_ / "folder");
  EXPECT_NE(ErrorOf(dir_ / "folder").find("is a directory"), std::string::npos);
  std::filesystem::create_symlink(dir_ / "old.md", dir_ / "link.md");
  EXPECT_NE(ErrorOf(dir_ / "link.md").find("is a symbolic link"), std::string::npos);
  ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0600), 0);
  EXPECT_NE(ErrorOf(dir_ / "fifo").find("is a fifo"), std::string::npos);
  EXPECT_NE(ErrorOf("/dev/null").find("is a character device"), std::string::npos);
  // A planted FILE.partial that is not a regular file would be written through: refused too.
  std::filesystem::create_symlink(dir_ / "old.md", dir_ / "victim.md.partial");
  EXPECT_NE(ErrorOf(dir_ / "victim.md").find("victim.md.partial"), std::string::npos);
}

TEST_F(OutputFileTest, CommitMovesThePartialFileAndFailureRemovesIt) {
  const std::filesystem::path file = dir_ / "out.txt";
  std::ofstream(PartialPathOf(file)) << "done";
  CommitPartialFile(file, "--out");
  EXPECT_TRUE(std::filesystem::is_regular_file(file));
  EXPECT_FALSE(std::filesystem::exists(PartialPathOf(file)));
  // The target turned into a folder while the file was written: refused, and nothing left.
  const std::filesystem::path taken = dir_ / "taken";
  std::ofstream(PartialPathOf(taken)) << "late";
  std::filesystem::create_directory(taken);
  EXPECT_THROW(CommitPartialFile(taken, "--out"), InputError);
  EXPECT_FALSE(std::filesystem::exists(PartialPathOf(taken)));
  EXPECT_TRUE(std::filesystem::is_directory(taken));
}

}  // namespace
}  // namespace fpas
