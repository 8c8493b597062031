#include <gtest/gtest.h>

#include "fpas/common/geometry.h"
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
