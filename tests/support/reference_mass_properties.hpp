#pragma once
// An independent computation of system mass properties for tests, and random
// part lists to feed it.

#include <Eigen/Dense>

#include <vector>

#include "satlayout/core/rng.hpp"
#include "satlayout/mass/part.hpp"

namespace satlayout::testing {

inline Part make_part(Shape shape, double mass, Eigen::Vector3d pos, Eigen::Matrix3d R = Eigen::Matrix3d::Identity()) {
  Part p;
  p.name = "p";
  p.shape = shape;
  p.mass = mass;
  p.position_B = pos;
  p.dcm_BP = R;
  return p;
}

inline Eigen::Matrix3d random_rotation(Rng& rng) {
  const Eigen::Vector3d axis(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
  return Eigen::AngleAxisd(uniform(rng, -3, 3), axis.normalized()).toRotationMatrix();
}

inline std::vector<Part> random_parts(Rng& rng, int n) {
  std::vector<Part> parts;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d pos(uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, 0, 3));
    const double m = uniform(rng, 0.1, 50);
    const Eigen::Matrix3d R = random_rotation(rng);
    switch (i % 6) {
      case 0: parts.push_back(make_part(SolidBox{{uniform(rng, .1, 1), uniform(rng, .1, 1), uniform(rng, .1, 1)}}, m, pos, R)); break;
      case 1: parts.push_back(make_part(SolidCylinder{uniform(rng, .1, .5), uniform(rng, .1, 1)}, m, pos, R)); break;
      case 2: parts.push_back(make_part(ThinPanel{{uniform(rng, 1, 3), uniform(rng, 1, 3), 0.02}}, m, pos, R)); break;
      case 3: parts.push_back(make_part(HollowCylinder{0.5, uniform(rng, 0, .45), uniform(rng, .1, 1)}, m, pos, R)); break;
      case 4: parts.push_back(make_part(PointMass{}, m, pos)); break;
      default: {
        Eigen::Matrix3d G;
        G << 3, -0.2, 0.1, -0.2, 4, -0.3, 0.1, -0.3, 5;
        parts.push_back(make_part(GivenInertia{G}, m, pos, R));
      }
    }
  }
  return parts;
}


// Independent path: inertia about the body origin term by term, with each
// shape's tensor built from its principal moments by explicit index sums,
// then moved to the CoM with the parallel-axis theorem.
inline Eigen::Matrix3d reference_inertia_about_com(const std::vector<Part>& parts, Eigen::Vector3d* com_out) {
  double m = 0;
  double first[3] = {0, 0, 0};
  double I_O[3][3] = {{0}};
  for (const auto& p : parts) {
    const Eigen::Matrix3d J = own_inertia_P(p);
    m += p.mass;
    for (int a = 0; a < 3; ++a) first[a] += p.mass * p.position_B[a];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        double rot = 0;
        for (int k = 0; k < 3; ++k)
          for (int l = 0; l < 3; ++l) rot += p.dcm_BP(a, k) * J(k, l) * p.dcm_BP(b, l);
        const double r2 = p.position_B.squaredNorm();
        I_O[a][b] += rot + p.mass * ((a == b ? r2 : 0.0) - p.position_B[a] * p.position_B[b]);
      }
  }
  Eigen::Vector3d c(first[0] / m, first[1] / m, first[2] / m);
  *com_out = c;
  Eigen::Matrix3d I;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) I(a, b) = I_O[a][b] - m * ((a == b ? c.squaredNorm() : 0.0) - c[a] * c[b]);
  return I;
}


}  // namespace satlayout::testing
