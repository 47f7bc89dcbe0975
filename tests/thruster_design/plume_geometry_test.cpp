// Exact cone-vs-rectangle test against analytic cases and a dense sampling.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "satlayout/thruster_design/plume_geometry.hpp"

using namespace satlayout;
using namespace satlayout::thruster_design;

namespace {
thrusters::Appendage rect(Eigen::Vector3d c, Eigen::Vector3d u, Eigen::Vector3d v) {
  thrusters::Appendage a;
  a.name = "r";
  a.center_B = c;
  a.half_edge_u_B = u;
  a.half_edge_v_B = v;
  return a;
}
}  // namespace

TEST(PlumeGeometry, AxisPiercingIsZero) {
  const auto r = rect({2, 0, 0}, {0, 1, 0}, {0, 0, 1});
  EXPECT_EQ(smallest_angle_to_rectangle({0, 0, 0}, {1, 0, 0}, r), 0.0);
  EXPECT_TRUE(plume_hits({0, 0, 0}, {1, 0, 0}, 0.0, r));
  // Pointing away: the nearest point is a corner/edge behind, angle > 90 deg.
  EXPECT_GT(smallest_angle_to_rectangle({0, 0, 0}, {-1, 0, 0}, r), 0.5 * M_PI);
}

TEST(PlumeGeometry, NearestPointInsideAnEdge) {
  // Plane x = 1, rectangle z in [1, 2], y in [-0.5, 0.5]: the nearest direction
  // is toward (1, 0, 1), the middle of the lower edge: angle atan(1) = 45 deg.
  const auto r = rect({1, 0, 1.5}, {0, 0.5, 0}, {0, 0, 0.5});
  const double a = smallest_angle_to_rectangle({0, 0, 0}, {1, 0, 0}, r);
  EXPECT_NEAR(a, M_PI / 4, 1e-14);
  EXPECT_TRUE(plume_hits({0, 0, 0}, {1, 0, 0}, M_PI / 4 + 1e-9, r));
  EXPECT_FALSE(plume_hits({0, 0, 0}, {1, 0, 0}, M_PI / 4 - 1e-9, r));
}

TEST(PlumeGeometry, StationaryPointOnASlantedEdge) {
  // Axis +z from the origin; the edge from (1, -5, 1) to (1, 5, 1) (rectangle
  // extends to x = 3): nearest direction (1, 0, 1): 45 deg, inside the edge.
  const auto r = rect({2, 0, 1}, {1, 0, 0}, {0, 5, 0});
  EXPECT_NEAR(smallest_angle_to_rectangle({0, 0, 0}, {0, 0, 1}, r), M_PI / 4, 1e-14);
}

TEST(PlumeGeometry, AgreesWithDenseSampling) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  int checked = 0;
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3d c(U(rng) * 3, U(rng) * 3, U(rng) * 3);
    const Eigen::Vector3d u(U(rng), U(rng), U(rng)), v(U(rng), U(rng), U(rng));
    if (u.cross(v).norm() < 0.1) continue;
    const auto r = rect(c, u, v);
    const Eigen::Vector3d axis = Eigen::Vector3d(U(rng), U(rng), U(rng)).normalized();
    const Eigen::Vector3d apex(U(rng) * 0.2, U(rng) * 0.2, U(rng) * 0.2);
    // The grid resolves angles only well away from the plane.
    if (std::abs((c - apex).dot(u.cross(v).normalized())) < 0.5) continue;
    const double exact = smallest_angle_to_rectangle(apex, axis, r);
    double sampled = M_PI;
    const int n = 120;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const Eigen::Vector3d q = c + (2.0 * i / n - 1) * u + (2.0 * j / n - 1) * v;
        sampled = std::min(sampled, std::acos(std::clamp((q - apex).normalized().dot(axis), -1.0, 1.0)));
      }
    EXPECT_LE(exact, sampled + 1e-12) << k;        // exact is the true minimum
    EXPECT_NEAR(exact, sampled, 0.03) << k;        // and the sampling comes close to it
    ++checked;
  }
}
