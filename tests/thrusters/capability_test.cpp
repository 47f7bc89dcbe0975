// Capability of a thruster set (SPEC §2.4), each quantity checked against an
// analytic case and against an independent method: the maximum torque along
// a direction against an LP solved by Clp, positive spanning against LP
// reachability of the six axis directions, the AMS volume against the Qhull
// hull of the AMS, the capability radius against the Qhull facets and against
// sampled directions.
#include "satlayout/thrusters/capability.hpp"

#include "satlayout/core/rng.hpp"
#include "support/ams_hull.hpp"

#include <coin/ClpSimplex.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

using namespace satlayout;
using namespace satlayout::thrusters;
using satlayout::test::ams_volume_by_hull;
using satlayout::test::capability_radius_by_hull;

namespace {

// max t s.t. A F = t u/|u|, 0 <= F <= f_max, t >= 0, by Clp's primal simplex.
double lp_max_torque_along(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max, const Eigen::Vector3d& u) {
  const int n = static_cast<int>(A.cols());
  const Eigen::Vector3d u_hat = u.normalized();
  std::vector<CoinBigIndex> start;
  std::vector<int> index;
  std::vector<double> value, collb(n + 1, 0.0), colub, obj(n + 1, 0.0);
  for (int j = 0; j <= n; ++j) {
    start.push_back(static_cast<CoinBigIndex>(index.size()));
    for (int r = 0; r < 3; ++r) {
      index.push_back(r);
      value.push_back(j < n ? A(r, j) : -u_hat[r]);
    }
    colub.push_back(j < n ? f_max[j] : COIN_DBL_MAX);
  }
  start.push_back(static_cast<CoinBigIndex>(index.size()));
  obj[n] = -1.0;  // maximise t
  const std::vector<double> rowb(3, 0.0);
  ClpSimplex lp;
  lp.setLogLevel(0);
  lp.loadProblem(n + 1, 3, start.data(), index.data(), value.data(), collb.data(), colub.data(), obj.data(),
                 rowb.data(), rowb.data());
  lp.primal();
  EXPECT_TRUE(lp.isProvenOptimal());
  return lp.getColSolution()[n];
}

Eigen::Matrix3Xd random_matrix(Rng& rng, int n) {
  Eigen::Matrix3Xd A(3, n);
  for (int j = 0; j < n; ++j)
    for (int r = 0; r < 3; ++r) A(r, j) = uniform(rng, -1.5, 1.5);
  return A;
}

Eigen::VectorXd random_bounds(Rng& rng, int n) {
  Eigen::VectorXd f(n);
  for (int j = 0; j < n; ++j) f[j] = uniform(rng, 1, 10);
  return f;
}

Eigen::Vector3d random_direction(Rng& rng) {
  // Uniform on the sphere: z uniform in [-1, 1], azimuth uniform.
  const double z = uniform(rng, -1, 1), phi = uniform(rng, 0, 2 * std::numbers::pi);
  const double s = std::sqrt(1 - z * z);
  return {s * std::cos(phi), s * std::sin(phi), z};
}

const std::vector<Eigen::Vector3d> kAxes{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};

// SPEC §2.6 reference torque matrix (per unit thrust), F_max = 10 N.
Eigen::Matrix3Xd reference_A() {
  Eigen::Matrix3Xd A(3, 6);
  A << -1, 1, -1, 1, 0, 0,  //
      0, 0, 0, 0, 1, -1,    //
      -1, 1, 1, -1, 0, 0;
  return A;
}

// Generators +-e_i with bounds 1..6: the AMS is the box [-4, 1] x [-5, 2] x [-6, 3].
std::pair<Eigen::Matrix3Xd, Eigen::VectorXd> axis_generators() {
  Eigen::Matrix3Xd A(3, 6);
  A << 1, 0, 0, -1, 0, 0,  //
      0, 1, 0, 0, -1, 0,   //
      0, 0, 1, 0, 0, -1;
  Eigen::VectorXd f(6);
  f << 1, 2, 3, 4, 5, 6;
  return {A, f};
}

}  // namespace

TEST(Capability, AxisGeneratorsGiveABox) {
  // Generators +-e_i: the AMS is the box [-f4, f1] x [-f5, f2] x [-f6, f3].
  const auto [A, f] = axis_generators();
  EXPECT_TRUE(positively_spans(A, f));
  EXPECT_NEAR(ams_volume(A, f), 5.0 * 7.0 * 9.0, 1e-12);
  EXPECT_NEAR(max_torque_along(A, f, {1, 0, 0}), 1, 1e-14);
  EXPECT_NEAR(max_torque_along(A, f, {-1, 0, 0}), 4, 1e-14);
  EXPECT_NEAR(max_torque_along(A, f, {0, 2, 0}), 2, 1e-14);
  EXPECT_NEAR(max_torque_along(A, f, {0, -1, 0}), 5, 1e-14);
  EXPECT_NEAR(max_torque_along(A, f, {0, 0, 1}), 3, 1e-14);
  EXPECT_NEAR(max_torque_along(A, f, {0, 0, -1}), 6, 1e-14);
  // Along (1, 1, 0): the x face (x = 1) is hit first, at t = sqrt(2).
  EXPECT_NEAR(max_torque_along(A, f, {1, 1, 0}), std::sqrt(2.0), 1e-14);
  // Along (-1, -1, -1): x = -4 is hit first, t = 4 sqrt(3).
  EXPECT_NEAR(max_torque_along(A, f, {-1, -1, -1}), 4 * std::sqrt(3.0), 1e-13);
  EXPECT_NEAR(capability_radius(A, f), 1.0, 1e-14);
}

TEST(Capability, HullOfAxisGeneratorsIsTheBox) {
  const auto [A, f] = axis_generators();
  EXPECT_NEAR(ams_volume_by_hull(A, f), 315.0, 1e-9);
  EXPECT_NEAR(capability_radius_by_hull(A, f), 1.0, 1e-12);
}

TEST(Capability, PositiveOctantDoesNotSpan) {
  const Eigen::Matrix3Xd A = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d f(2, 3, 5);
  EXPECT_FALSE(positively_spans(A, f));
  EXPECT_EQ(capability_radius(A, f), 0.0);
  EXPECT_NEAR(ams_volume(A, f), 30.0, 1e-12);
  EXPECT_NEAR(max_torque_along(A, f, {1, 0, 0}), 2, 1e-14);
  EXPECT_EQ(max_torque_along(A, f, {-1, 0, 0}), 0.0);
  EXPECT_EQ(max_torque_along(A, f, {1, -1e-3, 0}), 0.0);
  EXPECT_NEAR(max_torque_along(A, f, {1, 1, 1}), 2 * std::sqrt(3.0), 1e-13);
}

TEST(Capability, ReferenceConfigurationSpansWithHandDerivedTorques) {
  const Eigen::Matrix3Xd A = reference_A();
  const Eigen::VectorXd f = Eigen::VectorXd::Constant(6, 10.0);
  // Independent proof that A_ref spans: each of +-X, +-Y, +-Z is a
  // non-negative combination of columns (a2 + a4 = 2X, a1 + a3 = -2X,
  // a5 = Y, a6 = -Y, a2 + a3 = 2Z, a1 + a4 = -2Z), and those six generate R^3.
  const std::vector<std::pair<Eigen::Vector2i, Eigen::Vector3d>> combos{
      {{1, 3}, {2, 0, 0}}, {{0, 2}, {-2, 0, 0}}, {{1, 2}, {0, 0, 2}}, {{0, 3}, {0, 0, -2}}};
  for (const auto& [ij, v] : combos) EXPECT_EQ(A.col(ij[0]) + A.col(ij[1]), v);
  EXPECT_TRUE(positively_spans(A, f));
  // T1..T4 give an XZ diamond with vertices (+-20, 0, 0), (0, 0, +-20);
  // T5, T6 give Y in [-10, 10]: the AMS is a diamond prism.
  EXPECT_NEAR(max_torque_along(A, f, {1, 0, 0}), 20, 1e-12);
  EXPECT_NEAR(max_torque_along(A, f, {-1, 0, 0}), 20, 1e-12);
  EXPECT_NEAR(max_torque_along(A, f, {0, 1, 0}), 10, 1e-12);
  EXPECT_NEAR(max_torque_along(A, f, {0, -1, 0}), 10, 1e-12);
  EXPECT_NEAR(max_torque_along(A, f, {0, 0, 1}), 20, 1e-12);
  EXPECT_NEAR(max_torque_along(A, f, {0, 0, -1}), 20, 1e-12);
  // Along (1, 0, 1): the middle of the diamond's edge, (10, 0, 10).
  EXPECT_NEAR(max_torque_along(A, f, {1, 0, 1}), 10 * std::sqrt(2.0), 1e-12);
  // Diamond area 2 * 20^2 = 800 times Y extent 20.
  EXPECT_NEAR(ams_volume(A, f), 16000, 1e-9);
  // Nearest faces: the Y faces at 10 (the diamond's edges are at 20/sqrt(2)).
  EXPECT_NEAR(capability_radius(A, f), 10, 1e-12);
  for (const auto& u : kAxes) EXPECT_NEAR(max_torque_along(A, f, u), lp_max_torque_along(A, f, u), 1e-6);
}

TEST(Capability, ReferenceConfigurationHull) {
  const Eigen::Matrix3Xd A = reference_A();
  Eigen::VectorXd f = Eigen::VectorXd::Constant(6, 10.0);
  EXPECT_NEAR(ams_volume_by_hull(A, f), 16000, 1e-8);
  EXPECT_NEAR(capability_radius_by_hull(A, f), 10, 1e-10);
  f[0] = 0;  // T1 failed: the origin is on the boundary
  EXPECT_NEAR(capability_radius_by_hull(A, f), 0, 1e-10);
  EXPECT_NEAR(ams_volume_by_hull(A, f), ams_volume(A, f), 1e-9 * ams_volume(A, f));
}

TEST(Capability, ReferenceConfigurationIsNotSingleFailureTolerant) {
  const Eigen::Matrix3Xd A = reference_A();
  for (int failed = 0; failed < 6; ++failed) {
    SCOPED_TRACE("failed thruster T" + std::to_string(failed + 1));
    Eigen::VectorXd f = Eigen::VectorXd::Constant(6, 10.0);
    f[failed] = 0;
    // Each column is the only one with a positive component along itself
    // (a1: x + z < 0 only for a1; a5: y > 0 only for a5; ...), so its own
    // direction becomes unreachable when it fails.
    const Eigen::Vector3d lost = A.col(failed);
    for (int k = 0; k < 6; ++k)
      if (k != failed) {
        EXPECT_LE(A.col(k).dot(lost), 0.0);
      }
    EXPECT_FALSE(positively_spans(A, f));
    EXPECT_EQ(capability_radius(A, f), 0.0);
    EXPECT_EQ(max_torque_along(A, f, lost), 0.0);
    EXPECT_NEAR(lp_max_torque_along(A, f, lost), 0.0, 1e-9);
    EXPECT_NEAR(max_torque_along(A, f, -lost), lp_max_torque_along(A, f, -lost), 1e-6);
  }
  // T1 failed: +X needs only T2 and T4 (still 20), -X is lost entirely.
  Eigen::VectorXd f = Eigen::VectorXd::Constant(6, 10.0);
  f[0] = 0;
  EXPECT_NEAR(max_torque_along(A, f, {1, 0, 0}), 20, 1e-12);
  EXPECT_EQ(max_torque_along(A, f, {-1, 0, 0}), 0.0);
  EXPECT_NEAR(max_torque_along(A, f, {0, 0, 1}), 20, 1e-12);
  EXPECT_EQ(max_torque_along(A, f, {0, 0, -1}), 0.0);
  // T5 failed: no +Y torque at all, -Y unchanged.
  f = Eigen::VectorXd::Constant(6, 10.0);
  f[4] = 0;
  EXPECT_EQ(max_torque_along(A, f, {0, 1, 0}), 0.0);
  EXPECT_NEAR(max_torque_along(A, f, {0, -1, 0}), 10, 1e-12);
}

TEST(Capability, MaxTorqueAlongMatchesLpOnRandomConfigurations) {
  Rng rng(20261214);
  int spanning = 0, total = 0;
  for (int n = 4; n <= 12; ++n)
    for (int rep = 0; rep < 5; ++rep) {
      const Eigen::Matrix3Xd A = random_matrix(rng, n);
      const Eigen::VectorXd f = random_bounds(rng, n);
      spanning += positively_spans(A, f);
      ++total;
      for (int k = 0; k < 20; ++k) {
        const Eigen::Vector3d u = k < 6 ? kAxes[k] : random_direction(rng);
        const double t_lp = lp_max_torque_along(A, f, u);
        EXPECT_NEAR(max_torque_along(A, f, u), t_lp, 1e-6 * (1 + t_lp)) << "n = " << n << " u = " << u.transpose();
      }
    }
  // The sample must exercise both outcomes for the comparison to mean much.
  EXPECT_GT(spanning, 0);
  EXPECT_LT(spanning, total);
}

TEST(Capability, PositiveSpanningMatchesLpReachabilityOfTheAxes) {
  // The cone of the columns is R^3 iff it holds all six +-axis directions.
  Rng rng(42);
  int spanning = 0, total = 0;
  for (int n = 3; n <= 8; ++n)
    for (int rep = 0; rep < 12; ++rep) {
      const Eigen::Matrix3Xd A = random_matrix(rng, n);
      const Eigen::VectorXd f = random_bounds(rng, n);
      double worst = INFINITY;
      for (const auto& u : kAxes) worst = std::min(worst, lp_max_torque_along(A, f, u));
      const bool lp_spans = worst > 1e-7;
      EXPECT_EQ(positively_spans(A, f), lp_spans) << "n = " << n << " worst axis torque " << worst;
      EXPECT_EQ(capability_radius(A, f) > 0, lp_spans);
      spanning += lp_spans;
      ++total;
    }
  EXPECT_GT(spanning, 5);
  EXPECT_LT(spanning, total - 5);
}

TEST(Capability, VolumeFormulaMatchesQhullOnRandomConfigurations) {
  Rng rng(99);
  for (int n = 4; n <= 12; ++n)
    for (int rep = 0; rep < 3; ++rep) {
      const Eigen::Matrix3Xd A = random_matrix(rng, n);
      Eigen::VectorXd f = random_bounds(rng, n);
      if (rep == 2) f[0] = 0;  // a failed thruster
      const double v = ams_volume(A, f);
      EXPECT_NEAR(ams_volume_by_hull(A, f), v, 1e-9 * v) << "n = " << n;
      EXPECT_NEAR(capability_radius_by_hull(A, f), capability_radius(A, f), 1e-9 * (1 + capability_radius(A, f)))
          << "n = " << n;
    }
  // Degenerate generators: parallel pairs and a coplanar triple.
  Eigen::Matrix3Xd A = random_matrix(rng, 8);
  A.col(3) = -0.5 * A.col(0);
  A.col(4) = 2.0 * A.col(1);
  A.col(5) = A.col(1) - 0.3 * A.col(2);
  const Eigen::VectorXd f = random_bounds(rng, 8);
  EXPECT_NEAR(ams_volume_by_hull(A, f), ams_volume(A, f), 1e-9 * ams_volume(A, f));
  EXPECT_NEAR(capability_radius_by_hull(A, f), capability_radius(A, f), 1e-9 * (1 + capability_radius(A, f)));
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector3d u = random_direction(rng);
    const double t_lp = lp_max_torque_along(A, f, u);
    EXPECT_NEAR(max_torque_along(A, f, u), t_lp, 1e-6 * (1 + t_lp));
  }
}

TEST(Capability, RadiusIsTheMinimumOverDirectionsOfMaxTorque) {
  Rng rng(7);
  for (int n : {6, 8, 12}) {
    Eigen::Matrix3Xd A;
    Eigen::VectorXd f;
    do {
      A = random_matrix(rng, n);
      f = random_bounds(rng, n);
    } while (!positively_spans(A, f));
    const double r = capability_radius(A, f);
    ASSERT_GT(r, 0);
    // Brute force: sample directions, then walk downhill on the sphere from
    // the best sample (halving the step) to the minimum of max_torque_along.
    double best = INFINITY;
    Eigen::Vector3d u_best;
    for (int k = 0; k < 2000; ++k) {
      const Eigen::Vector3d u = random_direction(rng);
      const double t = max_torque_along(A, f, u);
      EXPECT_GE(t, r * (1 - 1e-12));  // every direction reaches at least r
      if (t < best) best = t, u_best = u;
    }
    EXPECT_LE(best, r * 1.05);
    const Eigen::Vector3d e1 = u_best.unitOrthogonal(), e2 = u_best.cross(e1);
    for (double step = 0.05; step > 1e-8; step /= 2)
      for (bool improved = true; improved;) {
        improved = false;
        for (const Eigen::Vector3d& du : {e1, Eigen::Vector3d(-e1), e2, Eigen::Vector3d(-e2)}) {
          const Eigen::Vector3d u = (u_best + step * du).normalized();
          const double t = max_torque_along(A, f, u);
          if (t < best) best = t, u_best = u, improved = true;
        }
      }
    EXPECT_GE(best, r * (1 - 1e-12));
    EXPECT_NEAR(best, r, 1e-6 * r);
    // And by the LP: every direction reaches at least r.
    for (int k = 0; k < 20; ++k) {
      const Eigen::Vector3d u = random_direction(rng);
      EXPECT_GE(lp_max_torque_along(A, f, u), r * (1 - 1e-7));
    }
  }
}

TEST(Capability, SplittingAGeneratorOrAddingDeadOnesChangesNothing) {
  // Z is a Minkowski sum: [0, g] = [0, g/2] + [0, g/2]; a zero column or a
  // failed thruster adds {0}.
  Rng rng(3);
  const Eigen::Matrix3Xd A = random_matrix(rng, 7);
  const Eigen::VectorXd f = random_bounds(rng, 7);
  Eigen::Matrix3Xd A2(3, 10);
  A2 << A, A.col(2), Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 2, 3);
  Eigen::VectorXd f2(10);
  f2 << f, 0, 5, 0;
  f2[2] = f[2] / 2;
  f2[7] = f[2] / 2;
  EXPECT_NEAR(ams_volume(A2, f2), ams_volume(A, f), 1e-9 * ams_volume(A, f));
  EXPECT_EQ(positively_spans(A2, f2), positively_spans(A, f));
  EXPECT_NEAR(capability_radius(A2, f2), capability_radius(A, f), 1e-12);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector3d u = random_direction(rng);
    EXPECT_NEAR(max_torque_along(A2, f2, u), max_torque_along(A, f, u), 1e-12);
  }
}

TEST(Capability, ScaleOfATorqueMatrixDoesNotMoveTheDecisions) {
  Rng rng(11);
  const Eigen::Matrix3Xd A = random_matrix(rng, 6);
  const Eigen::VectorXd f = random_bounds(rng, 6);
  for (double s : {1e-6, 1e6}) {
    EXPECT_EQ(positively_spans(s * A, f), positively_spans(A, f));
    EXPECT_NEAR(ams_volume(s * A, f), s * s * s * ams_volume(A, f), 1e-12 * s * s * s * ams_volume(A, f));
    EXPECT_NEAR(capability_radius(s * A, f), s * capability_radius(A, f), 1e-12 * s * capability_radius(A, f));
    const Eigen::Vector3d u(0.3, -0.4, 0.5);
    EXPECT_NEAR(max_torque_along(s * A, f, u), s * max_torque_along(A, f, u), 1e-12 * s * max_torque_along(A, f, u));
  }
  // A parallelepiped (three generators): its volume is |det|.
  const Eigen::Matrix3d P = random_matrix(rng, 3);
  EXPECT_NEAR(ams_volume(P, Eigen::Vector3d::Ones()), std::abs(P.determinant()), 1e-13);
}

TEST(Capability, FlatAmsIsHandledInItsPlane) {
  // All torques in the plane spanned by p and q: AMS is a zonogon.
  const Eigen::Vector3d p = Eigen::Vector3d(1, 2, 2).normalized();
  const Eigen::Vector3d q = p.cross(Eigen::Vector3d(0, 0, 1)).normalized();
  Rng rng(5);
  Eigen::Matrix3Xd A(3, 6);
  for (int j = 0; j < 6; ++j) A.col(j) = uniform(rng, -1, 1) * p + uniform(rng, -1, 1) * q;
  const Eigen::VectorXd f = random_bounds(rng, 6);
  EXPECT_FALSE(positively_spans(A, f));
  EXPECT_EQ(capability_radius(A, f), 0.0);
  EXPECT_LE(ams_volume(A, f), 1e-12);
  EXPECT_EQ(ams_volume_by_hull(A, f), 0.0);
  EXPECT_EQ(capability_radius_by_hull(A, f), 0.0);
  const Eigen::Vector3d normal = p.cross(q);
  EXPECT_EQ(max_torque_along(A, f, normal), 0.0);
  EXPECT_EQ(max_torque_along(A, f, p + 0.01 * normal), 0.0);
  int reachable = 0;
  for (int k = 0; k < 60; ++k) {
    const double phi = uniform(rng, 0, 2 * std::numbers::pi);
    const Eigen::Vector3d u = std::cos(phi) * p + std::sin(phi) * q;
    const double t_lp = lp_max_torque_along(A, f, u);
    reachable += t_lp > 1e-6;
    EXPECT_NEAR(max_torque_along(A, f, u), t_lp, 1e-6 * (1 + t_lp));
  }
  EXPECT_GT(reachable, 10);
  // Collinear generators: a segment.
  Eigen::Matrix3Xd L(3, 3);
  L << p, -2 * p, 0.5 * p;
  const Eigen::Vector3d fl(1, 2, 4);
  EXPECT_NEAR(max_torque_along(L, fl, p), 3.0, 1e-14);
  EXPECT_NEAR(max_torque_along(L, fl, -p), 4.0, 1e-14);
  EXPECT_EQ(max_torque_along(L, fl, q), 0.0);
  EXPECT_EQ(ams_volume(L, fl), 0.0);
  EXPECT_EQ(ams_volume_by_hull(L, fl), 0.0);
}

TEST(Capability, NoUsableThrusterAndBadInput) {
  const Eigen::Matrix3Xd empty(3, 0);
  EXPECT_FALSE(positively_spans(empty, Eigen::VectorXd(0)));
  EXPECT_EQ(ams_volume(empty, Eigen::VectorXd(0)), 0.0);
  EXPECT_EQ(max_torque_along(empty, Eigen::VectorXd(0), {1, 0, 0}), 0.0);
  EXPECT_EQ(capability_radius(empty, Eigen::VectorXd(0)), 0.0);
  const Eigen::Matrix3Xd A = reference_A();
  EXPECT_EQ(max_torque_along(A, Eigen::VectorXd::Zero(6), {1, 0, 0}), 0.0);
  EXPECT_THROW(max_torque_along(A, Eigen::VectorXd::Constant(6, 10), Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(ams_volume(A, Eigen::VectorXd::Constant(5, 10)), std::invalid_argument);
  EXPECT_THROW(positively_spans(A, Eigen::VectorXd::Constant(6, -1)), std::invalid_argument);
  Eigen::Matrix3Xd bad = A;
  bad(0, 0) = NAN;
  EXPECT_THROW(capability_radius(bad, Eigen::VectorXd::Constant(6, 10)), std::invalid_argument);
}
