// Rotation matrices of the one convention (v_ref = R v_local, right-hand rule).
#include "satlayout/core/rotation.hpp"

#include "satlayout/core/quaternion.hpp"

#include <gtest/gtest.h>

#include <numbers>

using namespace satlayout;

TEST(Rotation, PositiveAnglesTurnCounterClockwise) {
  const double h = std::numbers::pi / 2;
  EXPECT_LE((rotation_2d(h) * Eigen::Vector2d::UnitX() - Eigen::Vector2d::UnitY()).norm(), 1e-15);
  EXPECT_LE((rotation_about_z(h) * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_LE((rotation_about_axis(Eigen::Vector3d::UnitX(), h) * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ())
                .norm(),
            1e-15);
  EXPECT_LE((rotation_about_z(0.3).topLeftCorner<2, 2>() - rotation_2d(0.3)).norm(), 1e-16);
}

TEST(Rotation, AxisAngleMatrixAgreesWithTheQuaternion) {
  const Eigen::Vector3d u = Eigen::Vector3d(-1, 0.5, 2).normalized();
  const Eigen::Matrix3d R = rotation_about_axis(u, 1.1);
  EXPECT_LE((R - rotation_matrix(axis_angle(u, 1.1))).norm(), 1e-15);
  EXPECT_LE((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_NEAR(R.determinant(), 1, 1e-15);
  EXPECT_LE((R * u - u).norm(), 1e-15);  // the axis stays
}

TEST(Rotation, RotationVectorTurnsAboutItsDirectionByItsLength) {
  const Eigen::Vector3d tilt(0.01, -0.02, 0.005), d = Eigen::Vector3d(0.3, 0.4, -1).normalized();
  const Eigen::Vector3d turned = rotate_by_rotation_vector(d, tilt);
  EXPECT_LE((turned - rotation_about_axis(tilt.normalized(), tilt.norm()) * d).norm(), 1e-16);
  EXPECT_NEAR(turned.norm(), 1, 1e-15);
  // The angle between d and its image, seen about the tilt axis, is |tilt|.
  const Eigen::Vector3d u = tilt.normalized();
  const Eigen::Vector3d a = d - d.dot(u) * u, b = turned - turned.dot(u) * u;
  EXPECT_NEAR(std::atan2(a.cross(b).dot(u), a.dot(b)), tilt.norm(), 1e-14);
  EXPECT_EQ(rotate_by_rotation_vector(d, Eigen::Vector3d::Zero()), d);
}
