#pragma once
// Shared fixtures for the allocation tests: the example configurations and
// random thruster layouts on study T's 2 m cube.

#include "satlayout/core/rng.hpp"
#include "satlayout/thrusters/allocation.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

#include <cmath>
#include <string>

namespace satlayout::testing {

struct AllocationCase {
  std::string name;
  Eigen::Matrix3Xd A;
  Eigen::VectorXd f_max;
};

inline AllocationCase example_case(const std::string& file) {
  const auto c = thrusters::read_thruster_config_file(std::string(SATLAYOUT_SOURCE_DIR) + "/examples/thrusters/" + file);
  return {file, thrusters::torque_matrix(c, c.com_B.front()), thrusters::max_thrusts(c)};
}

inline Eigen::Vector3d random_unit(Rng& rng) {
  for (;;) {
    const Eigen::Vector3d v(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    const double r = v.norm();
    if (r > 0.1 && r <= 1) return v / r;
  }
}

struct CubeThruster {
  Eigen::Vector3d position, direction;
};

// A thruster on a random face of the 2 m cube, random position on the face,
// random direction with the exhaust leaving the body (d . outward normal < 0).
inline CubeThruster random_cube_thruster(Rng& rng) {
  const int face = static_cast<int>(uniform_index(rng, 6));
  const int axis = face / 2;
  const double side = face % 2 ? 1.0 : -1.0;
  Eigen::Vector3d r(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
  r[axis] = side;
  Eigen::Vector3d d = random_unit(rng);
  if (d[axis] * side > 0) d[axis] = -d[axis];
  return {r, d};
}

// n such thrusters of 10 N.
inline AllocationCase random_case(Rng& rng, int n) {
  AllocationCase c{"random-" + std::to_string(n), Eigen::Matrix3Xd(3, n), Eigen::VectorXd::Constant(n, 10.0)};
  for (int i = 0; i < n; ++i) {
    const CubeThruster t = random_cube_thruster(rng);
    c.A.col(i) = t.position.cross(t.direction);
  }
  return c;
}

// A demand of random direction, magnitude up to `reach` of the sum of the
// thrusters' largest torques / 3: a mix of attainable and unattainable demands.
inline Eigen::Vector3d random_demand(Rng& rng, const AllocationCase& c, double reach = 1.0) {
  double s = 0;
  for (Eigen::Index i = 0; i < c.A.cols(); ++i) s += c.f_max[i] * c.A.col(i).norm();
  return random_unit(rng) * uniform(rng, 0, reach * s / 3);
}

inline double torque_scale(const AllocationCase& c) {
  double s = 0;
  for (Eigen::Index i = 0; i < c.A.cols(); ++i) s = std::max(s, c.f_max[i] * c.A.col(i).norm());
  return s;
}

}  // namespace satlayout::testing
