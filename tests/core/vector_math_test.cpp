#include "satlayout/core/vector_math.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace satlayout;

TEST(VectorMath, SafeNormDoesNotOverflowOrUnderflow) {
  EXPECT_DOUBLE_EQ(safe_norm(Eigen::Vector3d(3e300, 4e300, 0)), 5e300);   // squares would be inf
  EXPECT_DOUBLE_EQ(safe_norm(Eigen::Vector3d(3e-300, 0, 4e-300)), 5e-300);  // squares would be 0
  EXPECT_DOUBLE_EQ(safe_norm(Eigen::Vector3d(1, 2, 2)), 3);
  EXPECT_EQ(safe_norm(Eigen::Vector3d::Zero()), 0);
  const double big = std::numeric_limits<double>::max() / 2;
  EXPECT_TRUE(std::isfinite(safe_norm(Eigen::Vector3d(big, big, 0))));
}

TEST(VectorMath, SafeNormalizedKeepsTheDirectionOfHugeAndTinyVectors) {
  const auto u = safe_normalized(Eigen::Vector3d(0, 1e308, 1e308));
  ASSERT_TRUE(u);
  EXPECT_NEAR((*u - Eigen::Vector3d(0, std::sqrt(0.5), std::sqrt(0.5))).norm(), 0, 1e-15);
  const auto t = safe_normalized(Eigen::Vector3d(0, 0, -4e-310));  // subnormal
  ASSERT_TRUE(t);
  EXPECT_EQ(*t, Eigen::Vector3d(0, 0, -1));
  EXPECT_NEAR(safe_normalized(Eigen::Vector3d(1, 2, 2))->norm(), 1, 1e-15);
}

TEST(VectorMath, SafeNormalizedRefusesZeroShortAndNonFiniteVectors) {
  EXPECT_FALSE(safe_normalized(Eigen::Vector3d::Zero()));
  EXPECT_FALSE(safe_normalized(Eigen::Vector3d(1e-10, 0, 0), 1e-9));
  EXPECT_TRUE(safe_normalized(Eigen::Vector3d(2e-9, 0, 0), 1e-9));
  EXPECT_FALSE(safe_normalized(Eigen::Vector3d(NAN, 0, 0)));
  EXPECT_FALSE(safe_normalized(Eigen::Vector3d(INFINITY, 1, 0)));
}
