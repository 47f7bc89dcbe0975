// Quaternions: the convention (body to inertial, Hamilton product), Euler
// sequences, the rotation vector; each against Eigen's independent forms.
#include "satlayout/core/quaternion.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

using namespace satlayout;

TEST(Quaternion, RotationMatrixTurnsBodyIntoInertial) {
  // 90 deg about Z: body X points along inertial Y.
  const Quaternion q = axis_angle(Eigen::Vector3d::UnitZ(), std::numbers::pi / 2);
  EXPECT_LE((rotation_matrix(q) * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_LE((rotation_matrix(multiply(q, conjugate(q))) - Eigen::Matrix3d::Identity()).norm(), 1e-15);
}

TEST(Quaternion, ProductComposesTheMatricesInOrder) {
  // R(a ⊗ b) = R(a) R(b), and the same as Eigen's (x, y, z, w) quaternions.
  const Quaternion a = axis_angle(Eigen::Vector3d(1, -2, 0.5), 0.7), b = axis_angle(Eigen::Vector3d(0.3, 1, 1), -1.9);
  EXPECT_LE((rotation_matrix(multiply(a, b)) - rotation_matrix(a) * rotation_matrix(b)).norm(), 1e-15);
  const Eigen::Quaterniond ea(a[0], a[1], a[2], a[3]);
  EXPECT_LE((rotation_matrix(a) - ea.toRotationMatrix()).norm(), 1e-15);
  EXPECT_LE((rotation_matrix(a) - Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix())
                .norm(),
            1e-15);
}

TEST(Quaternion, EulerSequenceIsIntrinsic) {
  // ZYX (yaw, pitch, roll) = rotations about Z, then the new Y, then the new X.
  const Eigen::Vector3d a(0.3, -0.2, 0.1);
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_LE((rotation_matrix(from_euler("ZYX", a)) - expected).norm(), 1e-14);
  EXPECT_LE((rotation_matrix(from_euler("321", a)) - expected).norm(), 1e-14);
  EXPECT_FALSE(valid_euler_sequence("ZZX"));
  EXPECT_THROW(from_euler("XY", a), std::invalid_argument);
}

TEST(Quaternion, RotationVectorIsAxisTimesAngleTheShortWay) {
  const Eigen::Vector3d u = Eigen::Vector3d(1, 2, 3).normalized();
  EXPECT_LE((rotation_vector(axis_angle(u, 0.4)) - 0.4 * u).norm(), 1e-15);
  EXPECT_LE((rotation_vector(-axis_angle(u, 0.4)) - 0.4 * u).norm(), 1e-15);  // q and -q: one rotation
  // 3.5 rad one way is 2 pi - 3.5 rad the other way.
  EXPECT_LE((rotation_vector(axis_angle(u, 3.5)) + (2 * std::numbers::pi - 3.5) * u).norm(), 1e-14);
  EXPECT_EQ(rotation_vector(identity_quaternion()), Eigen::Vector3d::Zero());
}
