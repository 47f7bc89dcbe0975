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

// --- allocate_and_fire: commanded and fired side by side, every policy, by hand.
namespace {

// Study T's reference set (A_ref, 10 N, 3.5 g/s, t_min 3 ms, t_s 0.2 s) and
// the demand (5, 0.1, 0) N*m: the minimum-norm allocation is T2 = T4 = 2.5 N
// (+X, 50 ms each) and T5 = 0.1 N (+Y, 2 ms, below t_min) - the only thruster
// with a +Y torque, so nothing can stand in for it.
FiredDemand reference_case(MinOnTimePolicy p) {
  const auto c = read_thruster_config_file(std::string(SATLAYOUT_SOURCE_DIR) + "/examples/thrusters/reference-6.yaml");
  const auto allocator = make_allocator(AllocationMethod::redistributed, torque_matrix(c, c.com_B.front()), max_thrusts(c));
  Firing firing(c, c.com_B.front(), p);
  FiredDemand d;
  allocate_and_fire(*allocator, firing, Eigen::Vector3d(5, 0.1, 0), d);
  return d;
}

// Seven unit torque vectors: +X twice (T1, T2), -X, +-Y, +-Z; 10 N, t_min 3 ms,
// t_s 0.2 s. The demand (0.2, 0, 0) N*m is split T1 = T2 = 0.1 N: 2 ms each.
struct TwinCase {
  Eigen::Matrix3Xd A{3, 7};
  Eigen::VectorXd f_max = Eigen::VectorXd::Constant(7, 10), mdot = Eigen::VectorXd::Constant(7, 3.5e-3),
                  t_min = Eigen::VectorXd::Constant(7, 0.003);
  TwinCase() { A << 1, 1, -1, 0, 0, 0, 0, 0, 0, 0, 1, -1, 0, 0, 0, 0, 0, 0, 0, 1, -1; }
  FiredDemand run(MinOnTimePolicy p, AllocationMethod m = AllocationMethod::redistributed) const {
    const auto allocator = make_allocator(m, A, f_max);
    Firing firing(A, f_max, mdot, t_min, 0.2, p);
    FiredDemand d;
    allocate_and_fire(*allocator, firing, Eigen::Vector3d(0.2, 0, 0), d);
    return d;
  }
};

}  // namespace

TEST(AllocateAndFire, DropShowsTheExactAllocationAndTheMissedFiredTorque) {
  const auto d = reference_case(MinOnTimePolicy::drop);
  EXPECT_LE(d.commanded.error, 1e-12);  // the allocation is exact ...
  EXPECT_NEAR(d.commanded.thrust[4], 0.1, 1e-12);
  EXPECT_NEAR(d.fired.commanded_on_time[4], 0.002, 1e-15);
  EXPECT_EQ(d.fired.on_time[4], 0.0);  // ... but T5's 2 ms pulse is not fired
  EXPECT_NEAR(d.fired_error, 0.1, 1e-12);  // |(0, 0.1, 0)|
  EXPECT_NEAR(d.fired.total_on_time, 0.1, 1e-14);
  EXPECT_NEAR(d.fired.fuel, 3.5e-3 * 0.1, 1e-15);
  EXPECT_EQ(d.fired_error, fired_error(d.fired, Eigen::Vector3d(5, 0.1, 0)));
}

TEST(AllocateAndFire, RoundUpAndCarryAreJudgedOnTheirFiredPulses) {
  const auto up = reference_case(MinOnTimePolicy::round_up);
  // T5 fires 3 ms: 10 N * 3 ms / 0.2 s = 0.15 N*m along +Y, 0.05 more than asked.
  EXPECT_NEAR(up.fired.on_time[4], 0.003, 1e-15);
  EXPECT_NEAR(up.fired_error, 0.05, 1e-12);
  EXPECT_NEAR(up.fired.total_on_time, 0.103, 1e-14);
  EXPECT_LE(up.commanded.error, 1e-12);
  // carry, nothing owed yet: the 2 ms are carried, not fired.
  const auto carry = reference_case(MinOnTimePolicy::carry);
  EXPECT_EQ(carry.fired.on_time[4], 0.0);
  EXPECT_NEAR(carry.fired_error, 0.1, 1e-12);
  EXPECT_NEAR(carry.fired.total_on_time, 0.1, 1e-14);
}

TEST(AllocateAndFire, ReallocateIsNeverWorseThanDrop) {
  // No thruster but T5 gives +Y: the re-allocation without T5 misses more, so the first round is fired.
  const auto r = reference_case(MinOnTimePolicy::reallocate);
  const auto d = reference_case(MinOnTimePolicy::drop);
  EXPECT_EQ(r.reallocations, 1);
  EXPECT_EQ(r.switched_off, 0u);
  EXPECT_EQ(r.fired_error, d.fired_error);
  EXPECT_EQ(r.fired.total_on_time, d.fired.total_on_time);
  // Randomly: reallocate's fired error never exceeds drop's.
  Rng rng(41);
  for (int k = 0; k < 40; ++k) {
    const auto c = random_case(rng, 8);
    const Eigen::VectorXd mdot = Eigen::VectorXd::Constant(8, 3.5e-3), tmin = Eigen::VectorXd::Constant(8, 0.003);
    const auto allocator = make_allocator(AllocationMethod::redistributed, c.A, c.f_max);
    Firing drop(c.A, c.f_max, mdot, tmin, 0.2, MinOnTimePolicy::drop);
    Firing re(c.A, c.f_max, mdot, tmin, 0.2, MinOnTimePolicy::reallocate);
    FiredDemand a, b;
    const Eigen::Vector3d m = random_demand(rng, c, 0.2);
    allocate_and_fire(*allocator, drop, m, a);
    allocate_and_fire(*allocator, re, m, b);
    EXPECT_LE(b.fired_error, a.fired_error + allocator->tolerance()) << k;
    for (Eigen::Index i = 0; i < 8; ++i) {
      EXPECT_TRUE(b.fired.on_time[i] == 0 || b.fired.on_time[i] >= 0.003) << k;
      if (b.switched_off >> i & 1u) {
        EXPECT_EQ(b.commanded.thrust[i], 0.0) << k;
      }
    }
  }
}

TEST(AllocateAndFire, ReallocateHandsAShortPulseToItsTwin) {
  const TwinCase twin;
  const auto drop = twin.run(MinOnTimePolicy::drop);
  EXPECT_NEAR(drop.commanded.thrust[0], 0.1, 1e-12);
  EXPECT_NEAR(drop.commanded.thrust[1], 0.1, 1e-12);
  EXPECT_NEAR(drop.fired_error, 0.2, 1e-12);  // both 2 ms pulses dropped
  EXPECT_EQ(drop.fired.total_on_time, 0.0);
  const auto up = twin.run(MinOnTimePolicy::round_up);
  EXPECT_NEAR(up.fired_error, 0.1, 1e-12);  // 2 x 0.15 N*m for 0.2
  EXPECT_NEAR(up.fired.total_on_time, 0.006, 1e-15);
  const auto re = twin.run(MinOnTimePolicy::reallocate);
  // T1 (the lower index of the tie) switched off: T2 takes 0.2 N, 4 ms, fired whole.
  EXPECT_EQ(re.switched_off, 1u);
  EXPECT_EQ(re.reallocations, 1);
  EXPECT_EQ(re.commanded.thrust[0], 0.0);
  EXPECT_NEAR(re.commanded.thrust[1], 0.2, 1e-12);
  EXPECT_NEAR(re.fired.on_time[1], 0.004, 1e-15);
  EXPECT_LE(re.fired_error, 1e-12);
  EXPECT_NEAR(re.fired.fuel, 3.5e-3 * 0.004, 1e-16);
  // The fuel-optimal LP puts all 0.2 N on one twin (a vertex): fired whole, nothing to re-allocate.
  const auto lp = twin.run(MinOnTimePolicy::reallocate, AllocationMethod::lp);
  EXPECT_EQ(lp.reallocations, 0);
  EXPECT_LE(lp.fired_error, 1e-12);
  EXPECT_NEAR(lp.fired.total_on_time, 0.004, 1e-15);
}

TEST(Firing, BadArgumentsThrow) {
  const Eigen::Matrix3Xd A = Eigen::Matrix3Xd::Identity(3, 3);
  const Eigen::VectorXd ok = Eigen::VectorXd::Ones(3);
  EXPECT_THROW(Firing(A, ok, ok, ok, 0.0, MinOnTimePolicy::drop), std::invalid_argument);
  EXPECT_THROW(Firing(A, -ok, ok, ok, 0.2, MinOnTimePolicy::drop), std::invalid_argument);
  EXPECT_THROW(Firing(A, Eigen::VectorXd::Ones(2), ok, ok, 0.2, MinOnTimePolicy::drop), std::invalid_argument);
  EXPECT_THROW(parse_enum<MinOnTimePolicy>("sometimes"), std::invalid_argument);
  EXPECT_EQ(parse_enum<MinOnTimePolicy>("round_up"), MinOnTimePolicy::round_up);
  EXPECT_EQ(parse_enum<MinOnTimePolicy>("reallocate"), MinOnTimePolicy::reallocate);
  EXPECT_EQ(enum_name(MinOnTimePolicy::reallocate), "reallocate");
}
