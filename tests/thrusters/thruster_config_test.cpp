#include "satlayout/thrusters/thruster_config.hpp"

#include <gtest/gtest.h>

using namespace satlayout::thrusters;

TEST(TorqueMatrix, ReferenceGeometryGivesAref) {
  // SPEC §2.6: corners of the -Y face with d = +Y, and (0, 0, ±1) with d = +X.
  ThrusterConfig c;
  const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> t{
      {{-1, -1, 1}, {0, 1, 0}}, {{1, -1, -1}, {0, 1, 0}}, {{1, -1, 1}, {0, 1, 0}},
      {{-1, -1, -1}, {0, 1, 0}}, {{0, 0, 1}, {1, 0, 0}}, {{0, 0, -1}, {1, 0, 0}}};
  for (std::size_t i = 0; i < t.size(); ++i)
    c.thrusters.push_back({"T" + std::to_string(i + 1), t[i].first, t[i].second, 10, 2845, 0.003});
  Eigen::Matrix<double, 3, 6> A_ref;
  A_ref << -1, 1, -1, 1, 0, 0,  //
      0, 0, 0, 0, 1, -1,        //
      -1, 1, 1, -1, 0, 0;
  EXPECT_EQ(torque_matrix(c, Eigen::Vector3d::Zero()), A_ref);
  // Moving the CoM by dc changes each column by -dc x d.
  const Eigen::Vector3d dc(0.1, -0.2, 0.05);
  const Eigen::Matrix3Xd moved = torque_matrix(c, dc);
  for (int i = 0; i < 6; ++i) EXPECT_LE((moved.col(i) - (A_ref.col(i) - dc.cross(t[i].second))).norm(), 1e-15);
  EXPECT_EQ(force_matrix(c).col(4), Eigen::Vector3d(1, 0, 0));
  EXPECT_DOUBLE_EQ(max_thrusts(c).sum(), 60.0);
  EXPECT_NEAR(c.thrusters[0].mass_flow(), 10.0 / 2845, 1e-15);
}
