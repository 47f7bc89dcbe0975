// Firing: on-times, each minimum-on-time policy, fuel and the torque of the fired pulses.
#include "satlayout/thrusters/firing.hpp"

#include <gtest/gtest.h>

#include "allocation_test_support.hpp"

using namespace satlayout;
using namespace satlayout::thrusters;
using namespace satlayout::testing;

namespace {

// Study T's thruster: 10 N, 3.5 g/s, t_min = 3 ms, t_s = 0.2 s, on the reference set.
Firing reference_firing(MinOnTimePolicy p) {
  const auto c = read_thruster_config_file(std::string(SATLAYOUT_SOURCE_DIR) + "/examples/thrusters/reference-6.yaml");
  return Firing(c, c.com_B.front(), p);
}

ThrustVector thrusts(std::initializer_list<double> f) {
  ThrustVector v(static_cast<Eigen::Index>(f.size()));
  Eigen::Index i = 0;
  for (double x : f) v[i++] = x;
  return v;
}

}  // namespace

TEST(Firing, OnTimeFuelAndTorqueAboveMinimum) {
  auto firing = reference_firing(MinOnTimePolicy::drop);
  // T2 = T4 = 1 N: 1/10 of 0.2 s = 20 ms each, torque (2, 0, 0) N*m.
  const auto r = firing.fire(thrusts({0, 1, 0, 1, 0, 0}));
  EXPECT_NEAR(r.on_time[1], 0.02, 1e-15);
  EXPECT_NEAR(r.on_time[3], 0.02, 1e-15);
  EXPECT_EQ(r.pulses, 2);
  EXPECT_NEAR(r.total_on_time, 0.04, 1e-15);
  EXPECT_NEAR(r.fuel, 3.5e-3 * 0.04, 1e-15);  // 140 mg
  EXPECT_LE((r.achieved - Eigen::Vector3d(2, 0, 0)).norm(), 1e-13);
}

TEST(Firing, OnTimeIsCappedAtThePeriod) {
  auto firing = reference_firing(MinOnTimePolicy::drop);
  const auto r = firing.fire(thrusts({0, 10, 0, 0, 0, 0}));
  EXPECT_DOUBLE_EQ(r.on_time[1], 0.2);
}

TEST(Firing, DropPolicyLosesShortPulses) {
  auto firing = reference_firing(MinOnTimePolicy::drop);
  // 0.1 N -> 2 ms < 3 ms: not fired; 0.2 N -> 4 ms: fired.
  const auto r = firing.fire(thrusts({0, 0.1, 0, 0.2, 0, 0}));
  EXPECT_EQ(r.on_time[1], 0.0);
  EXPECT_NEAR(r.on_time[3], 0.004, 1e-15);
  // Only T4 acts: a_4 = (1, 0, -1) times its 0.2 N average.
  EXPECT_LE((r.achieved - Eigen::Vector3d(0.2, 0, -0.2)).norm(), 1e-13);
}

TEST(Firing, RoundUpPolicyFiresTheMinimumPulse) {
  auto firing = reference_firing(MinOnTimePolicy::round_up);
  const auto r = firing.fire(thrusts({0, 0.1, 0, 0, 0, 0}));
  EXPECT_NEAR(r.on_time[1], 0.003, 1e-15);
  // 3 ms of 10 N over 0.2 s averages 0.15 N, more than the 0.1 N asked.
  EXPECT_LE((r.achieved - 0.15 * Eigen::Vector3d(1, 0, 1)).norm(), 1e-13);
  EXPECT_NEAR(r.fuel, 3.5e-3 * 0.003, 1e-16);
  EXPECT_EQ(firing.fire(thrusts({0, 0, 0, 0, 0, 0})).pulses, 0);
}

TEST(Firing, CarryPolicyConservesOnTimeOverPeriods) {
  auto firing = reference_firing(MinOnTimePolicy::carry);
  // 0.05 N -> 1 ms per period: fires 3 ms every third period.
  double total = 0;
  int pulses = 0;
  for (int k = 0; k < 30; ++k) {
    const auto r = firing.fire(thrusts({0, 0.05, 0, 0, 0, 0}));
    total += r.on_time[1];
    pulses += r.pulses;
    if (r.pulses) {
      EXPECT_GE(r.on_time[1], 0.003 - 1e-15);
    }
  }
  EXPECT_EQ(pulses, 10);
  EXPECT_NEAR(total + firing.carried()[1], 30 * 0.001, 1e-14);
  firing.reset();
  EXPECT_EQ(firing.carried()[1], 0.0);
}

TEST(Firing, CarryPolicyMatchesCommandedImpulseOnRandomSequences) {
  Rng rng(31);
  auto firing = reference_firing(MinOnTimePolicy::carry);
  Eigen::VectorXd commanded = Eigen::VectorXd::Zero(6), fired = Eigen::VectorXd::Zero(6);
  for (int k = 0; k < 1000; ++k) {
    ThrustVector f(6);
    for (int i = 0; i < 6; ++i) f[i] = uniform01(rng) < 0.5 ? uniform(rng, 0, 0.3) : 0.0;
    const auto r = firing.fire(f);
    for (int i = 0; i < 6; ++i) {
      commanded[i] += r.commanded_on_time[i];
      fired[i] += r.on_time[i];
      if (r.on_time[i] > 0) {
        EXPECT_GE(r.on_time[i], 0.003 - 1e-15);
      }
    }
  }
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(fired[i] + firing.carried()[i], commanded[i], 1e-12);
    EXPECT_LT(firing.carried()[i], 0.003);
  }
}

TEST(Firing, ZeroMinimumOnTimeReproducesTheAllocation) {
  Rng rng(32);
  const auto c = example_case("geo-12.yaml");
  const Eigen::VectorXd mdot = Eigen::VectorXd::Constant(12, 3.5e-3), tmin = Eigen::VectorXd::Zero(12);
  for (auto p : {MinOnTimePolicy::drop, MinOnTimePolicy::round_up, MinOnTimePolicy::carry}) {
    Firing firing(c.A, c.f_max, mdot, tmin, 0.2, p);
    const auto alloc = make_allocator(AllocationMethod::lp, c.A, c.f_max);
    for (int k = 0; k < 100; ++k) {
      const auto a = alloc->allocate(random_demand(rng, c, 0.3));
      const auto r = firing.fire(a.thrust);
      EXPECT_LE((r.achieved - a.achieved).norm(), 1e-12);
      EXPECT_NEAR(r.fuel, 3.5e-3 * 0.2 * a.thrust.sum() / 10, 1e-15);
    }
  }
}

TEST(Firing, BadArgumentsThrow) {
  const Eigen::Matrix3Xd A = Eigen::Matrix3Xd::Identity(3, 3);
  const Eigen::VectorXd ok = Eigen::VectorXd::Ones(3);
  EXPECT_THROW(Firing(A, ok, ok, ok, 0.0, MinOnTimePolicy::drop), std::invalid_argument);
  EXPECT_THROW(Firing(A, -ok, ok, ok, 0.2, MinOnTimePolicy::drop), std::invalid_argument);
  EXPECT_THROW(Firing(A, Eigen::VectorXd::Ones(2), ok, ok, 0.2, MinOnTimePolicy::drop), std::invalid_argument);
  EXPECT_THROW(parse_enum<MinOnTimePolicy>("sometimes"), std::invalid_argument);
  EXPECT_EQ(parse_enum<MinOnTimePolicy>("round_up"), MinOnTimePolicy::round_up);
}
