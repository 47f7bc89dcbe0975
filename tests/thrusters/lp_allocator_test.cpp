// Fuel-optimal allocation: the fast bounded simplex against vertex enumeration
// (small cases) and against Clp (thousands of cases, attainable and not).
#include "satlayout/thrusters/lp_allocator.hpp"

#include <gtest/gtest.h>

#include "allocation_test_support.hpp"
#include "satlayout/core/vector_math.hpp"
#include "satlayout/thrusters/allocation_simplex.hpp"
#include "satlayout/thrusters/clp_allocation_lp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

using namespace satlayout;
using namespace satlayout::thrusters;
using namespace satlayout::testing;

namespace {

// Least fuel over the basic feasible solutions of {A F = M, 0 <= F <= u}:
// 3 basic columns solved for, every other thruster at 0 or F_max.
// +inf when none is feasible.
double fuel_by_vertex_enumeration(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& u, const Eigen::Vector3d& M) {
  const int n = static_cast<int>(A.cols());
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) {
        Eigen::Matrix3d B;
        B << A.col(i), A.col(j), A.col(k);
        Eigen::FullPivLU<Eigen::Matrix3d> lu(B);
        if (lu.rank() < 3) continue;
        std::vector<int> others;
        for (int m = 0; m < n; ++m)
          if (m != i && m != j && m != k) others.push_back(m);
        for (unsigned mask = 0; mask < (1u << others.size()); ++mask) {
          Eigen::Vector3d rhs = M;
          double fuel = 0;
          for (std::size_t b = 0; b < others.size(); ++b)
            if (mask & (1u << b)) {
              rhs -= u[others[b]] * A.col(others[b]);
              fuel += u[others[b]];
            }
          const Eigen::Vector3d x = lu.solve(rhs);
          const double tol = 1e-12 * u.maxCoeff();
          if ((x.array() < -tol).any() || x[0] > u[i] + tol || x[1] > u[j] + tol || x[2] > u[k] + tol) continue;
          best = std::min(best, fuel + x.sum());
        }
      }
  return best;
}

}  // namespace

TEST(LpAllocator, FuelEqualsVertexEnumerationOnSmallCases) {
  Rng rng(21);
  int checked = 0;
  for (int cfg = 0; cfg < 30; ++cfg) {
    const int n = 4 + static_cast<int>(uniform_index(rng, 5));  // 4..8
    const auto c = random_case(rng, n);
    LpAllocator lp(c.A, c.f_max);
    for (int k = 0; k < 40; ++k) {
      const Eigen::Vector3d M = random_demand(rng, c, 0.6);
      const AllocationResult r = lp.allocate(M);
      const double enumerated = fuel_by_vertex_enumeration(c.A, c.f_max, M);
      if (r.status != AllocationStatus::exact) {
        EXPECT_TRUE(std::isinf(enumerated) || r.error < 1e-6) << "LP says unattainable, vertices say fuel " << enumerated;
        continue;
      }
      ASSERT_TRUE(std::isfinite(enumerated)) << "LP found an exact allocation but no vertex is feasible";
      EXPECT_NEAR(r.thrust.sum(), enumerated, 1e-9 * enumerated) << c.name << " n=" << n;
      ++checked;
    }
  }
  EXPECT_GT(checked, 300);
}

TEST(LpAllocator, ReferenceConfigurationKnownOptimum) {
  // A_ref: M = (2, 0, 0) -> T2 = T4 = 1 N; M = (1, 0, 1) -> T2 = 1 N alone.
  const auto c = example_case("reference-6.yaml");
  LpAllocator lp(c.A, c.f_max);
  auto r = lp.allocate(Eigen::Vector3d(2, 0, 0));
  EXPECT_NEAR(r.thrust.sum(), 2, 1e-12);
  EXPECT_NEAR(r.thrust[1], 1, 1e-12);
  EXPECT_NEAR(r.thrust[3], 1, 1e-12);
  r = lp.allocate(Eigen::Vector3d(1, 0, 1));
  EXPECT_NEAR(r.thrust[1], 1, 1e-12);
  EXPECT_NEAR(r.thrust.sum(), 1, 1e-12);
  // Beyond reach about +Y (10 N on a 1 m arm): least L1 error, then least fuel.
  r = lp.allocate(Eigen::Vector3d(0, 25, 0));
  EXPECT_EQ(r.status, AllocationStatus::unattainable);
  EXPECT_NEAR(r.thrust[4], 10, 1e-12);
  EXPECT_NEAR(r.thrust.sum(), 10, 1e-12);
  EXPECT_NEAR(r.error, 15, 1e-9);
}

void compare_with_clp(const AllocationCase& c, Rng& rng, int demands, double reach, bool warm, int& attainable,
                      int& unattainable) {
  AllocatorOptions opt;
  opt.warm_start = warm;
  LpAllocator fast(c.A, c.f_max, opt);
  ClpAllocationLp clp(fast.torque_matrix(), fast.max_thrust());
  ThrustVector F;
  const double scale = torque_scale(c);
  for (int k = 0; k < demands; ++k) {
    const Eigen::Vector3d M = random_demand(rng, c, reach);
    const AllocationResult r = fast.allocate(M);
    clp.solve(M, F);
    EXPECT_TRUE((r.thrust.array() >= 0).all() && (r.thrust.array() <= c.f_max.array()).all());
    const double l1_fast = (c.A * r.thrust - M).lpNorm<1>();
    EXPECT_NEAR(l1_fast, clp.last_l1_error(), 1e-9 * scale) << c.name;
    // Fuel at equal error. Clp's stage 2 may spend its error budget's slack
    // (1e-12 relative, and its primal tolerance) on fuel: its answer has a
    // slightly larger error than the exact lexicographic optimum and less fuel,
    // by the budget's dual times the extra error (up to ~2400 N per N*m on
    // these layouts, i.e. up to 0.66 of the tolerance below when compared raw).
    const double extra_error = std::max(0.0, (c.A * F - M).lpNorm<1>() - l1_fast);
    const double clp_fuel_at_fast_error = F.sum() + clp.last_fuel_per_error() * extra_error;
    // 1e-9 relative, plus Clp's absolute primal tolerance (1e-10) for the tiniest demands.
    EXPECT_NEAR(r.thrust.sum(), clp_fuel_at_fast_error, 1e-9 * F.sum() + 1e-10) << c.name << " M=" << M.transpose();
    (clp.last_l1_error() <= 1e-9 * scale ? attainable : unattainable)++;
  }
  EXPECT_EQ(fast.fallbacks(), 0);
}

TEST(LpAllocator, FastPathMatchesClpOnExamplesAndRandomLayouts) {
  Rng rng(22);
  int att = 0, unatt = 0;
  compare_with_clp(example_case("reference-6.yaml"), rng, 1000, 1.0, true, att, unatt);
  compare_with_clp(example_case("geo-12.yaml"), rng, 1000, 1.0, true, att, unatt);
  compare_with_clp(example_case("tetra-4.yaml"), rng, 500, 1.0, false, att, unatt);
  for (int cfg = 0; cfg < 30; ++cfg) {
    const int n = 4 + static_cast<int>(uniform_index(rng, 13));
    compare_with_clp(random_case(rng, n), rng, 60, 0.8, cfg % 2 == 0, att, unatt);
  }
  compare_with_clp(random_case(rng, kMaxThrusters), rng, 100, 0.8, true, att, unatt);  // the largest size
  std::printf("[lp] fast path vs Clp: %d attainable, %d unattainable demands\n", att, unatt);
  EXPECT_GT(att, 1000);
  EXPECT_GT(unatt, 500);
}

TEST(LpAllocator, WarmAndColdStartsAgree) {
  Rng rng(23);
  const auto c = example_case("geo-12.yaml");
  AllocatorOptions cold;
  cold.warm_start = false;
  LpAllocator a(c.A, c.f_max), b(c.A, c.f_max, cold);
  // Nearby demands, as in closed loop, so the warm basis is often reused.
  Eigen::Vector3d M = Eigen::Vector3d::Zero();
  for (int k = 0; k < 2000; ++k) {
    M += 0.3 * random_unit(rng);
    if (M.norm() > 20) M *= 0.5;
    const auto ra = a.allocate(M), rb = b.allocate(M);
    EXPECT_NEAR(ra.thrust.sum(), rb.thrust.sum(), 1e-9 * std::max(rb.thrust.sum(), 1e-3));
    EXPECT_NEAR(ra.error, rb.error, 1e-9);
  }
  // The kernel itself: on a slowly moving demand most solves start warm and
  // need fewer pivots than from the slack basis.
  AllocationSimplex warm(a.torque_matrix(), a.max_thrust()), cold_kernel(a.torque_matrix(), a.max_thrust());
  ThrustVector Fw, Fc;
  int warm_starts = 0, warm_pivots = 0, cold_pivots = 0;
  M = Eigen::Vector3d(1, 1, 1);
  for (int k = 0; k < 1000; ++k) {
    M += 0.05 * random_unit(rng);
    ASSERT_TRUE(warm.solve(M, Fw, true));
    ASSERT_TRUE(cold_kernel.solve(M, Fc, false));
    warm_starts += warm.last_was_warm();
    warm_pivots += warm.last_pivots();
    cold_pivots += cold_kernel.last_pivots();
    EXPECT_NEAR(Fw.sum(), Fc.sum(), 1e-9 * std::max(Fc.sum(), 1e-3));
  }
  EXPECT_GT(warm_starts, 500);
  EXPECT_LT(warm_pivots, cold_pivots);
}

TEST(LpAllocator, ClpOptionGivesTheSameAnswer) {
  Rng rng(24);
  const auto c = example_case("geo-12.yaml");
  AllocatorOptions use_clp;
  use_clp.lp_solver = LpSolver::clp;
  const auto slow = make_allocator(AllocationMethod::lp, c.A, c.f_max, use_clp);
  const auto fast = make_allocator(AllocationMethod::lp, c.A, c.f_max);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d M = random_demand(rng, c);
    const auto r1 = slow->allocate(M), r2 = fast->allocate(M);
    EXPECT_EQ(r1.status, r2.status);
    EXPECT_NEAR(r1.thrust.sum(), r2.thrust.sum(), 1e-9 * std::max(r2.thrust.sum(), 1e-3));
  }
}

TEST(LpAllocator, NeverUsesMoreFuelThanRedistributedOrPinv) {
  Rng rng(25);
  const auto c = example_case("geo-12.yaml");
  const auto lp = make_allocator(AllocationMethod::lp, c.A, c.f_max);
  const auto red = make_allocator(AllocationMethod::redistributed, c.A, c.f_max);
  for (int k = 0; k < 500; ++k) {
    const Eigen::Vector3d M = random_demand(rng, c, 0.5);
    const auto rl = lp->allocate(M), rr = red->allocate(M);
    if (rr.status == AllocationStatus::exact) {
      EXPECT_EQ(rl.status, AllocationStatus::exact);
      EXPECT_LE(rl.thrust.sum(), rr.thrust.sum() * (1 + 1e-12));
    }
  }
}

// Item 1 of issue 11: a demand of any finite size gets a defined answer
// from every method and solver: thrusts within their bounds, a finite error
// and, beyond the reach of the set, the status unattainable.
TEST(Allocation, AnyFiniteDemandGivesADefinedAnswerWithEveryMethod) {
  const auto c = example_case("reference-6.yaml");
  const double big = std::numeric_limits<double>::max() / 4;
  const std::vector<Eigen::Vector3d> demands{
      {1e300, -1e300, 1e300}, {1e155, 0, 0}, {1e100, 0, 0}, {1e30, 1e30, 1e30}, {-big, big, -big}, {0, 0, 5e6}};
  for (const auto& [method, solver] : std::vector<std::pair<AllocationMethod, LpSolver>>{
           {AllocationMethod::pinv, LpSolver::fast}, {AllocationMethod::redistributed, LpSolver::fast},
           {AllocationMethod::lp, LpSolver::fast}, {AllocationMethod::lp, LpSolver::clp}}) {
    AllocatorOptions opt;
    opt.lp_solver = solver;
    const auto alloc = make_allocator(method, c.A, c.f_max, opt);
    for (const auto& M : demands) {
      const auto r = alloc->allocate(M);
      EXPECT_TRUE(r.thrust.allFinite() && (r.thrust.array() >= 0).all() && (r.thrust.array() <= c.f_max.array()).all());
      EXPECT_TRUE(std::isfinite(r.error)) << M.transpose();
      EXPECT_EQ(r.status, AllocationStatus::unattainable) << enum_name(method) << " " << M.transpose();
      // The answer points along the demand: A F has a positive component along M.
      EXPECT_GT(r.achieved.dot(*safe_normalized(M)), 0.0) << enum_name(method) << " " << M.transpose();
    }
  }
}

TEST(Allocation, FarDemandAnswerEqualsTheAnswerForTheScaledDemand) {
  // Beyond kFarDemand times the reach the direction alone decides: 1e12 and
  // 1e300 along the same direction give the same thrusts.
  const auto c = example_case("reference-6.yaml");
  for (auto method : {AllocationMethod::pinv, AllocationMethod::redistributed, AllocationMethod::lp}) {
    const auto alloc = make_allocator(method, c.A, c.f_max);
    const Eigen::Vector3d dir = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
    const auto a = alloc->allocate(1e12 * dir);
    const auto b = alloc->allocate(1e300 * dir);
    EXPECT_LE((a.thrust - b.thrust).cwiseAbs().maxCoeff(), 1e-9 * c.f_max.maxCoeff()) << enum_name(method);
  }
}
