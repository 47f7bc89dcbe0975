// The pointing error: the rotation from target to attitude, in body axes.
#include "satlayout/attitude/attitude_error.hpp"

#include <gtest/gtest.h>

using namespace satlayout;
using namespace satlayout::attitude;

TEST(AttitudeError, ErrorIsTheRotationVectorTheShortWay) {
  const Quaternion t = axis_angle(Eigen::Vector3d(1, 2, 3), 0.4);
  const Quaternion q = multiply(t, axis_angle(Eigen::Vector3d::UnitY(), 0.05));
  EXPECT_LE((attitude_error(t, q) - Eigen::Vector3d(0, 0.05, 0)).norm(), 1e-14);
  EXPECT_LE((attitude_error(t, -q) - Eigen::Vector3d(0, 0.05, 0)).norm(), 1e-14);  // q and -q: one attitude
  EXPECT_NEAR(error_angle(identity_quaternion(), axis_angle(Eigen::Vector3d::UnitZ(), 3.0)), 3.0, 1e-14);
}
