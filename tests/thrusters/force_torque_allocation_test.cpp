// Force-and-torque allocation (SPEC §5.2): the canted pair's η = cos θ, the
// fast 6-row simplex against Clp and against vertex enumeration, the best
// effort against the fuel LP, the statuses.
#include "satlayout/thrusters/force_torque_allocation.hpp"

#include <gtest/gtest.h>

#include "allocation_test_support.hpp"
#include "satlayout/thrusters/firing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

using namespace satlayout;
using namespace satlayout::thrusters;
using namespace satlayout::testing;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

struct Geometry {
  Eigen::Matrix3Xd D, A;
  Eigen::VectorXd f_max;
};

// n thrusters on random faces of the 2 m cube (as random_case), keeping the directions.
Geometry random_geometry(Rng& rng, int n) {
  Geometry g{Eigen::Matrix3Xd(3, n), Eigen::Matrix3Xd(3, n), Eigen::VectorXd::Constant(n, 10.0)};
  for (int i = 0; i < n; ++i) {
    const CubeThruster t = random_cube_thruster(rng);
    g.D.col(i) = t.direction;
    g.A.col(i) = t.position.cross(t.direction);
  }
  return g;
}

// Two thrusters at (-a, 0, 0) and (a, 0, 0), each canted by θ from +Y toward
// the other: their lateral forces and torques cancel.
Geometry canted_pair(double theta, double a = 0.8) {
  Geometry g{Eigen::Matrix3Xd(3, 2), Eigen::Matrix3Xd(3, 2), Eigen::VectorXd::Constant(2, 10.0)};
  g.D.col(0) = Eigen::Vector3d(std::sin(theta), std::cos(theta), 0);
  g.D.col(1) = Eigen::Vector3d(-std::sin(theta), std::cos(theta), 0);
  g.A.col(0) = Eigen::Vector3d(-a, 0, 0).cross(Eigen::Vector3d(g.D.col(0)));
  g.A.col(1) = Eigen::Vector3d(a, 0, 0).cross(Eigen::Vector3d(g.D.col(1)));
  return g;
}

// Least sum F over the vertices of {D F = f, A F = tau, 0 <= F <= u}: six
// basic thrusters solved for, the others at 0 or F_max. +inf when none is feasible.
double fuel_by_vertex_enumeration(const Geometry& g, const Eigen::Vector3d& f, const Eigen::Vector3d& tau) {
  const int n = static_cast<int>(g.D.cols());
  Eigen::MatrixXd M(6, n);
  M << g.D, g.A;
  Eigen::Matrix<double, 6, 1> b;
  b << f, tau;
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> pick(n, 0);
  std::fill(pick.end() - 6, pick.end(), 1);
  do {
    std::vector<int> basic, other;
    for (int j = 0; j < n; ++j) (pick[j] ? basic : other).push_back(j);
    Eigen::Matrix<double, 6, 6> B;
    for (int k = 0; k < 6; ++k) B.col(k) = M.col(basic[k]);
    const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(B);
    if (lu.rank() < 6) continue;
    for (unsigned mask = 0; mask < (1u << other.size()); ++mask) {
      Eigen::Matrix<double, 6, 1> rhs = b;
      double fuel = 0;
      for (std::size_t k = 0; k < other.size(); ++k)
        if (mask & (1u << k)) {
          rhs -= g.f_max[other[k]] * M.col(other[k]);
          fuel += g.f_max[other[k]];
        }
      const Eigen::Matrix<double, 6, 1> x = lu.solve(rhs);
      const double tol = 1e-9;
      bool ok = true;
      for (int k = 0; k < 6; ++k) ok = ok && x[k] >= -tol && x[k] <= g.f_max[basic[k]] + tol;
      if (ok && (B * x - rhs).norm() <= 1e-9 * (1 + rhs.norm())) best = std::min(best, fuel + x.sum());
    }
  } while (std::next_permutation(pick.begin(), pick.end()));
  return best;
}

// The LP's first objective: |u.DF - |f|| + the lateral excess beyond the
// bound, per component, + |A F - tau|_1 / arm.
double weighted_l1_error(const Geometry& g, const ThrustVector& F, const ForceTorqueDemand& d, double arm) {
  const double f_u = d.force.norm();
  const Eigen::Vector3d u = f_u > 0 ? Eigen::Vector3d(d.force / f_u) : Eigen::Vector3d::UnitX();
  const auto [v1, v2] = lateral_axes(u);
  const Eigen::Vector3d force = g.D * F;
  const double b = d.max_parasitic_ratio * f_u;
  return std::abs(u.dot(force) - f_u) + std::max(std::abs(v1.dot(force)) - b, 0.0) +
         std::max(std::abs(v2.dot(force)) - b, 0.0) + (g.A * F - d.torque).lpNorm<1>() / arm;
}

}  // namespace

TEST(ForceTorqueAllocation, LateralAxesCompleteTheFrame) {
  Rng rng(3);
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d u = random_unit(rng);
    const auto [v1, v2] = lateral_axes(u);
    EXPECT_NEAR(v1.norm(), 1, 1e-15);
    EXPECT_NEAR(v2.norm(), 1, 1e-15);
    EXPECT_NEAR(u.dot(v1), 0, 1e-15);
    EXPECT_NEAR(u.dot(v2), 0, 1e-15);
    EXPECT_NEAR(u.cross(v1).dot(v2), 1, 1e-15);  // right-handed
  }
}

TEST(ForceTorqueAllocation, CantedPairHasEfficiencyCosTheta) {
  for (const double theta : {0.0, 10 * kDeg, 30 * kDeg, 60 * kDeg}) {
    const Geometry g = canted_pair(theta);
    ForceTorqueAllocator alloc(g.D, g.A, g.f_max);
    ForceTorqueResult r;
    alloc.allocate_burn(Eigen::Vector3d::UnitY(), 0, r);
    ASSERT_EQ(r.status, AllocationStatus::exact) << theta;
    EXPECT_NEAR(r.thrust[0], 10, 1e-12);
    EXPECT_NEAR(r.thrust[1], 10, 1e-12);
    EXPECT_NEAR(r.efficiency, std::cos(theta), 1e-15) << theta;
    EXPECT_NEAR(r.along, 20 * std::cos(theta), 1e-12);
    EXPECT_NEAR(r.parasitic_force.norm(), 0, 1e-12);
    EXPECT_NEAR(r.torque.norm(), 0, 1e-12);
    // A smaller force: each thruster f / (2 cos θ), the same η.
    const auto s = alloc.allocate({Eigen::Vector3d(0, 5, 0), Eigen::Vector3d::Zero(), 0});
    ASSERT_EQ(s.status, AllocationStatus::exact);
    EXPECT_NEAR(s.thrust[0], 2.5 / std::cos(theta), 1e-12);
    EXPECT_NEAR(s.efficiency, std::cos(theta), 1e-15);
    // Best effort: both at F_max.
    alloc.maximize_force(Eigen::Vector3d::UnitY(), Eigen::Vector3d::Zero(), 0, r);
    EXPECT_EQ(r.status, AllocationStatus::exact);
    EXPECT_NEAR(r.along, 20 * std::cos(theta), 1e-9);
    // Fired over a full period the pulses give the same η.
    Firing firing(g.A, g.f_max, Eigen::VectorXd::Constant(2, 3.5e-3), Eigen::VectorXd::Constant(2, 3e-3), 0.2,
                  MinOnTimePolicy::drop);
    const auto fired = firing.fire(r.thrust);
    const Eigen::Vector3d force = g.D * (g.f_max.cwiseProduct(fired.on_time) / 0.2);
    EXPECT_NEAR(force.y() / (g.f_max.cwiseProduct(fired.on_time) / 0.2).sum(), std::cos(theta), 1e-15);
  }
}

TEST(ForceTorqueAllocation, CantedPairCannotPushSideways) {
  const Geometry g = canted_pair(30 * kDeg);
  ForceTorqueAllocator fast(g.D, g.A, g.f_max);
  AllocatorOptions opt;
  opt.lp_solver = LpSolver::clp;
  ForceTorqueAllocator clp(g.D, g.A, g.f_max, {}, opt);
  const ForceTorqueDemand demand{Eigen::Vector3d(1, 0, 0), Eigen::Vector3d::Zero(), 0};
  const auto a = fast.allocate(demand), b = clp.allocate(demand);
  EXPECT_EQ(a.status, AllocationStatus::unattainable);
  EXPECT_EQ(b.status, AllocationStatus::unattainable);
  EXPECT_NEAR(a.force_error, b.force_error, 1e-9);
  ForceTorqueResult r;
  fast.allocate_burn(Eigen::Vector3d::UnitX(), 0, r);
  EXPECT_EQ(r.status, AllocationStatus::unattainable);
}

TEST(ForceTorqueAllocation, FastEqualsClpToOneInOneBillion) {
  Rng rng(35);
  int exact = 0, unattainable = 0;
  AllocatorOptions opt;
  opt.lp_solver = LpSolver::clp;
  for (int cfg = 0; cfg < 40; ++cfg) {
    const int n = 6 + static_cast<int>(uniform_index(rng, 11));  // 6..16
    const Geometry g = random_geometry(rng, n);
    ForceTorqueAllocator fast(g.D, g.A, g.f_max), ref(g.D, g.A, g.f_max, {}, opt);
    for (int k = 0; k < 25; ++k) {
      // Half the demands from a random thrust vector (attainable with ratio 0), half random.
      ForceTorqueDemand d;
      if (k % 2 == 0) {
        Eigen::VectorXd F(n);
        for (int i = 0; i < n; ++i) F[i] = uniform(rng, 0, 10);
        d.force = g.D * F;
        d.torque = g.A * F;
      } else {
        d.force = random_unit(rng) * uniform(rng, 0, 30);
        d.torque = random_unit(rng) * uniform(rng, 0, 20);
      }
      d.max_parasitic_ratio = k % 3 == 0 ? 0.0 : uniform(rng, 0, 0.3);
      const auto a = fast.allocate(d), b = ref.allocate(d);
      ASSERT_EQ(a.status, b.status) << cfg << " " << k;
      const double fuel_a = a.thrust.dot(fast.propellant_cost()), fuel_b = b.thrust.dot(ref.propellant_cost());
      if (a.status == AllocationStatus::exact) {
        EXPECT_NEAR(fuel_a, fuel_b, 1e-9 * std::max(fuel_b, 1.0)) << cfg << " " << k;
        ++exact;
      } else {
        // Equal weighted L1 error (the first objective; its optimum need not be unique).
        const double ea = weighted_l1_error(g, a.thrust, d, fast.arm()), eb = weighted_l1_error(g, b.thrust, d, ref.arm());
        EXPECT_NEAR(ea, eb, 1e-9 * (1 + eb)) << cfg << " " << k;
        ++unattainable;
      }
    }
    EXPECT_EQ(fast.fallbacks(), 0);
  }
  EXPECT_GT(exact, 400);
  EXPECT_GT(unattainable, 100);
}

TEST(ForceTorqueAllocation, FuelEqualsVertexEnumerationOnSmallCases) {
  Rng rng(53);
  int checked = 0;
  for (int cfg = 0; cfg < 20; ++cfg) {
    const int n = 7 + static_cast<int>(uniform_index(rng, 3));  // 7..9
    const Geometry g = random_geometry(rng, n);
    ForceTorqueAllocator alloc(g.D, g.A, g.f_max);
    for (int k = 0; k < 10; ++k) {
      Eigen::VectorXd F(n);
      for (int i = 0; i < n; ++i) F[i] = uniform(rng, 0, 10);
      const ForceTorqueDemand d{g.D * F, g.A * F, 0};
      const auto r = alloc.allocate(d);
      ASSERT_EQ(r.status, AllocationStatus::exact);
      const double enumerated = fuel_by_vertex_enumeration(g, d.force, d.torque);
      ASSERT_TRUE(std::isfinite(enumerated));
      EXPECT_NEAR(r.thrust.sum(), enumerated, 1e-9 * enumerated) << n;
      EXPECT_LE(r.thrust.sum(), F.sum() + 1e-9);  // never more than the pattern the demand came from
      ++checked;
    }
  }
  EXPECT_EQ(checked, 200);
}

TEST(ForceTorqueAllocation, BestEffortIsTheLargestAttainableForce) {
  Rng rng(71);
  int checked = 0;
  for (int cfg = 0; cfg < 30; ++cfg) {
    const Geometry g = random_geometry(rng, 8 + static_cast<int>(uniform_index(rng, 6)));
    ForceTorqueAllocator alloc(g.D, g.A, g.f_max);
    const Eigen::Vector3d u = random_unit(rng);
    const double ratio = cfg % 2 ? 0.0 : 0.2;
    ForceTorqueResult best;
    alloc.maximize_force(u, Eigen::Vector3d::Zero(), ratio, best);
    EXPECT_EQ(best.status, AllocationStatus::exact);
    if (best.along < 1e-6) continue;
    // The fuel LP attains just below that force and not 1 % above it.
    EXPECT_EQ(alloc.allocate({u * best.along * (1 - 1e-9), Eigen::Vector3d::Zero(), ratio}).status,
              AllocationStatus::exact);
    EXPECT_EQ(alloc.allocate({u * best.along * 1.01, Eigen::Vector3d::Zero(), ratio}).status,
              AllocationStatus::unattainable);
    // The burn pattern is the least-propellant one: at least as efficient, at most as strong.
    ForceTorqueResult burn;
    alloc.allocate_burn(u, ratio, burn);
    EXPECT_EQ(burn.status, AllocationStatus::exact);
    EXPECT_GE(burn.efficiency, best.efficiency - 1e-9);
    EXPECT_LE(burn.along, best.along + 1e-9);
    EXPECT_NEAR(burn.thrust.cwiseQuotient(g.f_max).maxCoeff(), 1, 1e-12);  // the busiest thruster full on
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST(ForceTorqueAllocation, Geo12CannotBurnNorthOrSouth) {
  // Its thrusters all push in the XZ plane (docs/propulsion.md): no N-S ΔV.
  const auto c = read_thruster_config_file(std::string(SATLAYOUT_SOURCE_DIR) + "/examples/thrusters/geo-12.yaml");
  ForceTorqueAllocator alloc(c, c.com_B.front());
  ForceTorqueResult r;
  for (const double side : {1.0, -1.0}) {
    const Eigen::Vector3d u = side * Eigen::Vector3d::UnitY();
    alloc.allocate_burn(u, 0.05, r);
    EXPECT_EQ(r.status, AllocationStatus::unattainable);
    EXPECT_EQ(r.thrust.sum(), 0);
  }
}

TEST(ForceTorqueAllocation, RejectsBadInput) {
  const Geometry g = canted_pair(0.1);
  EXPECT_THROW(ForceTorqueAllocator(g.D, g.A.leftCols(1), g.f_max), std::invalid_argument);
  Eigen::Matrix3Xd D = g.D;
  D(0, 0) = 2;
  EXPECT_THROW(ForceTorqueAllocator(D, g.A, g.f_max), std::invalid_argument);
  ForceTorqueAllocator alloc(g.D, g.A, g.f_max);
  ForceTorqueResult r;
  EXPECT_THROW(alloc.allocate_burn(Eigen::Vector3d::Zero(), 0, r), std::invalid_argument);
  EXPECT_THROW(alloc.allocate({Eigen::Vector3d(0, 1, 0), Eigen::Vector3d::Zero(), -1}), std::invalid_argument);
  EXPECT_THROW(alloc.allocate({Eigen::Vector3d(NAN, 1, 0), Eigen::Vector3d::Zero(), 0}), std::invalid_argument);
  // Far beyond reach: unattainable, finite errors.
  const auto far = alloc.allocate({Eigen::Vector3d(0, 1e200, 0), Eigen::Vector3d::Zero(), 0});
  EXPECT_EQ(far.status, AllocationStatus::unattainable);
  EXPECT_TRUE(std::isfinite(far.force_error));
}
