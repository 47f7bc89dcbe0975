// Redistributed allocation: always inside the bounds, zero error for every
// demand the LP (Clp) finds attainable, least-squares error otherwise, and
// fuel close to the LP optimum on the example configurations.
#include "satlayout/thrusters/redistributed_allocator.hpp"

#include <gtest/gtest.h>

#include "allocation_test_support.hpp"
#include "satlayout/thrusters/clp_allocation_lp.hpp"
#include "satlayout/thrusters/lp_allocator.hpp"

using namespace satlayout;
using namespace satlayout::thrusters;
using namespace satlayout::testing;

namespace {

struct Tally {
  int attainable = 0, unattainable = 0, greedy_missed = 0;
  double fuel_redistributed = 0, fuel_lp = 0, worst_ratio = 1;

  Tally& operator+=(const Tally& t) {
    attainable += t.attainable;
    unattainable += t.unattainable;
    greedy_missed += t.greedy_missed;
    fuel_redistributed += t.fuel_redistributed;
    fuel_lp += t.fuel_lp;
    worst_ratio = std::max(worst_ratio, t.worst_ratio);
    return *this;
  }
};

// Checks every demand against Clp's verdict; returns counts for the report.
Tally check_against_lp(const AllocationCase& c, Rng& rng, int demands, double reach) {
  RedistributedAllocator alloc(c.A, c.f_max);
  ClpAllocationLp clp(alloc.torque_matrix(), alloc.max_thrust());
  const double scale = torque_scale(c);
  Tally t;
  ThrustVector F_lp;
  for (int k = 0; k < demands; ++k) {
    const Eigen::Vector3d M = random_demand(rng, c, reach);
    const AllocationResult r = alloc.allocate(M);
    EXPECT_TRUE((r.thrust.array() >= 0).all() && (r.thrust.array() <= c.f_max.array()).all()) << c.name;
    EXPECT_NEAR((c.A * r.thrust - r.achieved).norm(), 0, 1e-12 * scale);
    clp.solve(M, F_lp);
    const double lp_err = (c.A * F_lp - M).norm();
    if (clp.last_l1_error() <= 1e-9 * scale) {
      ++t.attainable;
      EXPECT_LE(r.error, 1e-9 * scale) << c.name << " demand " << M.transpose() << " stage "
                                       << static_cast<int>(alloc.last_stage());
      EXPECT_EQ(r.status, AllocationStatus::exact);
      if (alloc.last_stage() != RedistributedAllocator::Stage::greedy) ++t.greedy_missed;
      const double fr = r.thrust.sum(), fl = F_lp.sum();
      t.fuel_redistributed += fr;
      t.fuel_lp += fl;
      if (fl > 1e-9) t.worst_ratio = std::max(t.worst_ratio, fr / fl);
      EXPECT_GE(fr, fl * (1 - 1e-9));  // nothing beats the fuel optimum
    } else {
      ++t.unattainable;
      // Least squares: no worse in the 2-norm than the L1-optimal point.
      EXPECT_LE(r.error, lp_err + 1e-9 * scale) << c.name;
      EXPECT_EQ(r.status, AllocationStatus::unattainable);
    }
  }
  return t;
}

void report(const std::string& name, const Tally& t) {
  std::printf("[redistributed] %-16s attainable %5d unattainable %5d greedy missed %5.1f %% of attainable, "
              "fuel ratio redistributed/LP %.4f (worst single demand %.3f)\n",
              name.c_str(), t.attainable, t.unattainable, 100.0 * t.greedy_missed / std::max(t.attainable, 1),
              t.fuel_redistributed / std::max(t.fuel_lp, 1e-300), t.worst_ratio);
}

// Thousands of demands on an example: zero error wherever the LP says
// attainable, and a thrust sum within 10 % of the LP optimum.
void expect_example_matches_lp(const std::string& file, std::uint64_t seed) {
  Rng rng(seed);
  const auto c = example_case(file + ".yaml");
  const Tally t = check_against_lp(c, rng, 3000, 1.0);
  report(file, t);
  EXPECT_GT(t.attainable, 500);
  EXPECT_GT(t.unattainable, 100);
  EXPECT_LE(t.fuel_redistributed, 1.10 * t.fuel_lp);
}

}  // namespace

TEST(RedistributedAllocator, ReferenceConfigurationAgainstLp) { expect_example_matches_lp("reference-6", 11); }

TEST(RedistributedAllocator, Geo12ConfigurationAgainstLp) { expect_example_matches_lp("geo-12", 12); }

TEST(RedistributedAllocator, RandomConfigurationsAgainstLp) {
  Rng rng(13);
  Tally all;
  for (int cfg = 0; cfg < 40; ++cfg) {
    const int n = 4 + static_cast<int>(uniform_index(rng, 13));  // 4..16 thrusters
    const auto c = random_case(rng, n);
    const Tally t = check_against_lp(c, rng, 100, 0.8);
    all += t;
  }
  report("random 4..16", all);
  const Tally big = check_against_lp(random_case(rng, kMaxThrusters), rng, 100, 0.8);  // the largest size
  EXPECT_GT(big.attainable, 10);
  EXPECT_GT(all.greedy_missed, 0);  // the completion stages were exercised
}

TEST(RedistributedAllocator, Random12ThrusterCubeLayouts) {
  Rng rng(14);
  Tally all;
  double miss_min = 1, miss_max = 0;
  for (int cfg = 0; cfg < 20; ++cfg) {
    const auto c = random_case(rng, 12);
    const Tally t = check_against_lp(c, rng, 150, 0.8);
    const double miss = static_cast<double>(t.greedy_missed) / std::max(t.attainable, 1);
    miss_min = std::min(miss_min, miss);
    miss_max = std::max(miss_max, miss);
    all += t;
  }
  report("random 12", all);
  std::printf("[redistributed] greedy miss rate per random 12-thruster layout: %.1f %% to %.1f %%\n",
              100 * miss_min, 100 * miss_max);
  EXPECT_GT(all.attainable, 1000);
}

TEST(RedistributedAllocator, InteriorDemandOnReferenceIsMinimumNorm) {
  // M = (1, 0, 0) on A_ref: the pair T2, T4 at 0.5 N each, everything else 0.
  const auto c = example_case("reference-6.yaml");
  RedistributedAllocator alloc(c.A, c.f_max);
  const auto r = alloc.allocate(Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(alloc.last_stage(), RedistributedAllocator::Stage::greedy);
  Eigen::VectorXd expected(6);
  expected << 0, 0.5, 0, 0.5, 0, 0;
  EXPECT_LE((r.thrust - expected).norm(), 1e-14);
  EXPECT_EQ(r.status, AllocationStatus::exact);
}

TEST(RedistributedAllocator, SaturatedDemandPinsAtMaximum) {
  // 30 N*m about Y needs 30 N from T5 alone (arm 1 m): beyond 10 N, so T5 pins
  // at F_max and the best answer is 10 N*m with 20 N*m left over.
  const auto c = example_case("reference-6.yaml");
  RedistributedAllocator alloc(c.A, c.f_max);
  const auto r = alloc.allocate(Eigen::Vector3d(0, 30, 0));
  EXPECT_NEAR(r.thrust[4], 10, 1e-12);
  EXPECT_NEAR(r.error, 20, 1e-9);
  EXPECT_EQ(r.status, AllocationStatus::unattainable);
}

TEST(RedistributedAllocator, FailedThrusterIsNeverFired) {
  Rng rng(15);
  auto c = example_case("geo-12.yaml");
  c.f_max[3] = 0;
  RedistributedAllocator alloc(c.A, c.f_max);
  for (int k = 0; k < 500; ++k) EXPECT_EQ(alloc.allocate(random_demand(rng, c)).thrust[3], 0.0);
}

TEST(RedistributedAllocator, DegenerateLayoutsAgainstLp) {
  Rng rng(16);
  // Rank 2: every torque in the XY plane (thrust along Z from the -Z face),
  // with demands in that plane; and a set with repeated columns.
  AllocationCase planar{"planar-8", Eigen::Matrix3Xd(3, 8), Eigen::VectorXd::Constant(8, 10.0)};
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d r(uniform(rng, -1, 1), uniform(rng, -1, 1), -1);
    planar.A.col(i) = r.cross(Eigen::Vector3d::UnitZ());
  }
  RedistributedAllocator alloc(planar.A, planar.f_max);
  ClpAllocationLp clp(alloc.torque_matrix(), alloc.max_thrust());
  ThrustVector F;
  int attainable = 0;
  for (int k = 0; k < 500; ++k) {
    Eigen::Vector3d M = random_demand(rng, planar, 0.8);
    M.z() = 0;
    const auto r = alloc.allocate(M);
    EXPECT_TRUE((r.thrust.array() >= 0).all() && (r.thrust.array() <= 10).all());
    clp.solve(M, F);
    if (clp.last_l1_error() <= 1e-9 * torque_scale(planar)) {
      ++attainable;
      EXPECT_LE(r.error, 1e-9 * torque_scale(planar)) << M.transpose();
    }
  }
  EXPECT_GT(attainable, 100);
  auto repeated = example_case("reference-6.yaml");
  Eigen::Matrix3Xd A2(3, 12);
  A2 << repeated.A, repeated.A;
  const Tally t = check_against_lp({"reference-6 twice", A2, Eigen::VectorXd::Constant(12, 5.0)}, rng, 500, 1.0);
  EXPECT_GT(t.attainable, 100);
  EXPECT_LE(t.fuel_redistributed, t.fuel_lp * (1 + 1e-9));  // as on the single set: minimum norm = least fuel
}
