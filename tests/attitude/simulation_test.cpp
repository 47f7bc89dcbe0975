// Closed loop: split steps, fuel bookkeeping, slew settling against ω_n and ζ, stop flag.
#include "satlayout/attitude/simulation.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <numbers>

#include "attitude_test_support.hpp"

using namespace satlayout;
using namespace satlayout::attitude;

namespace {
constexpr double kDeg = std::numbers::pi / 180;
const auto no_disturbance = [](double, const State&) { return Eigen::Vector3d::Zero().eval(); };
}  // namespace

TEST(Simulation, SplitStepGivesTheAnalyticImpulse) {
  // One thruster, torque τ about X for t_on = 13.7 ms of a 0.2 s period, from rest:
  // ω = τ t_on / Ixx, θ = τ t_on² / (2 Ixx) + ω (t_s - t_on), to round-off.
  const double Ixx = 1218.6, tau = 10.0, t_on = 0.0137, ts = 0.2;
  const RigidBody body(Eigen::Vector3d(Ixx, 442.2, 1429.4).asDiagonal());
  thrusters::TorqueMatrix A(3, 2);
  A.col(0) = Eigen::Vector3d(tau, 0, 0);
  A.col(1) = Eigen::Vector3d(0, 5, 0);
  thrusters::ThrustVector on(2);
  on << t_on, 0;
  State x = make_state(identity_quaternion(), Eigen::Vector3d::Zero());
  propagate_period(body, x, 0, ts, ts, on, A, no_disturbance);
  const double w = tau * t_on / Ixx;
  EXPECT_NEAR(x[4], w, 1e-16);
  EXPECT_EQ(x[5], 0.0);
  const double theta = tau * t_on * t_on / (2 * Ixx) + w * (ts - t_on);
  EXPECT_NEAR(2 * std::atan2(x[1], x[0]), theta, 1e-15);
  // The same impulse smeared over the period (torque τ t_on / t_s for all of
  // t_s) gives θ = τ t_on t_s / (2 Ixx) instead: the propagator's two answers
  // differ by τ t_on (t_s - t_on) / (2 Ixx), 1e8 times the tolerance above, so
  // the first check tells a split step from a smeared one.
  thrusters::TorqueMatrix smeared(3, 1);
  smeared.col(0) = Eigen::Vector3d(tau * t_on / ts, 0, 0);
  thrusters::ThrustVector whole(1);
  whole << ts;
  State y = make_state(identity_quaternion(), Eigen::Vector3d::Zero());
  propagate_period(body, y, 0, ts, ts, whole, smeared, no_disturbance);
  const double theta_smeared = 2 * std::atan2(y[1], y[0]);
  EXPECT_NEAR(theta_smeared, tau * t_on * ts / (2 * Ixx), 1e-15);
  EXPECT_NEAR(2 * std::atan2(x[1], x[0]) - theta_smeared, tau * t_on * (ts - t_on) / (2 * Ixx), 1e-15);
  EXPECT_NEAR(y[4], x[4], 1e-16);  // the same impulse: the same rate
}

TEST(Simulation, SlewSettlesInTheTimeOfItsNaturalFrequencyAndDamping) {
  // 5 deg about X, ω_n = 0.3 rad/s, ζ = 0.7 (no saturation: K θ = 9.6 N*m < 20 N*m).
  // Linear second order, 2 % band: t_s ≈ ln(1 / (0.02 sqrt(1 - ζ²))) / (ζ ω_n).
  const auto config = attitude_testing::study_t_reference();
  const double wn = 0.3, zeta = 0.7;
  auto m = attitude_testing::slew_about_x(5 * kDeg, wn, zeta, 120);
  m.settling_band = 0.02 * 5 * kDeg;
  const auto r = simulate(config, m, nominal_plant(config, m));
  ASSERT_TRUE(r.settling_time.has_value());
  const double expected = std::log(1 / (0.02 * std::sqrt(1 - zeta * zeta))) / (zeta * wn);
  EXPECT_GT(*r.settling_time, 0.7 * expected);
  EXPECT_LT(*r.settling_time, 1.3 * expected);
  EXPECT_LE(*r.max_error_after_settling, m.settling_band);
  EXPECT_LT(r.final_error, m.settling_band);
  EXPECT_EQ(r.unattainable_periods, 0);
  // Rows: t = 0 and one per period.
  EXPECT_EQ(r.time.size(), 601u);
  EXPECT_NEAR(r.error.front(), 5 * kDeg, 1e-12);
}

TEST(Simulation, FuelIsMassFlowTimesTotalOnTime) {
  const auto config = attitude_testing::study_t_reference();
  auto m = attitude_testing::slew_about_x(5 * kDeg, 0.3, 0.7, 60);
  m.controller.min_on_time_policy = thrusters::MinOnTimePolicy::drop;
  const auto r = simulate(config, m, nominal_plant(config, m));
  ASSERT_GT(r.pulses, 0);
  EXPECT_NEAR(r.fuel, 3.5e-3 * r.total_on_time, 1e-12 * r.fuel);
  double on = 0, fuel = 0;
  long pulses = 0;
  for (const auto& t : r.per_thruster) {
    on += t.on_time;
    fuel += t.fuel;
    pulses += t.pulses;
  }
  EXPECT_NEAR(on, r.total_on_time, 1e-12);
  EXPECT_NEAR(fuel, r.fuel, 1e-15);
  EXPECT_EQ(pulses, r.pulses);
  // The timeseries on-times add up to the same total.
  double rows = 0;
  for (double v : r.on_time) rows += v;
  EXPECT_NEAR(rows, r.total_on_time, 1e-12);
}

TEST(Simulation, StopFlagEndsTheRunAtAPeriodAndKeepsTheResults) {
  const auto config = attitude_testing::study_t_reference();
  const auto m = attitude_testing::slew_about_x(5 * kDeg, 0.3, 0.7, 60);
  int calls = 0;
  SimulationOptions o;
  o.should_stop = [&] { return ++calls > 50; };
  const auto r = simulate(config, m, nominal_plant(config, m), o);
  EXPECT_TRUE(r.stopped);
  EXPECT_NEAR(r.simulated_time, 50 * 0.2, 1e-12);
  EXPECT_EQ(r.time.size(), 51u);  // t = 0 and 50 periods; the stop point is the last of them
  EXPECT_NEAR(r.time.back(), 10.0, 1e-12);
}

TEST(Simulation, DeadBandSavesFuelInAHoldUnderAConstantTorque) {
  // Hold against 0.05 N*m: without a dead band the loop fights every period; with 0.5 deg it limit-cycles.
  const auto config = attitude_testing::study_t_reference();
  Maneuver m;
  m.controller.gain_mode = GainMode::proportional_gain;
  m.controller.proportional_gain = Eigen::Vector3d::Constant(kStudyTGain);
  m.disturbances.constant_torque_B = Eigen::Vector3d(0.05, 0, 0);
  m.segments.push_back({SegmentType::hold, 600, std::nullopt, "hold"});
  const auto tight = simulate(config, m, nominal_plant(config, m));
  m.controller.dead_band = 0.5 * kDeg;
  const auto loose = simulate(config, m, nominal_plant(config, m));
  EXPECT_LT(loose.pulses, tight.pulses);
  EXPECT_LT(loose.final_error, 0.6 * kDeg);
  // Both return the impulse the disturbance brings, 0.05 N*m × 600 s, with +X thrusters of 10 N × 1 m:
  // on-time ≈ 3 s (the attitude error stays bounded, so the impulses balance).
  EXPECT_NEAR(tight.total_on_time * 10 * 1.0, 0.05 * 600, 0.2 * 0.05 * 600);
  EXPECT_NEAR(loose.total_on_time * 10 * 1.0, 0.05 * 600, 0.2 * 0.05 * 600);
}

TEST(Simulation, ConfigurationWithoutMassPropertiesIsAnInputError) {
  auto config = attitude_testing::study_t_reference();
  config.mass_properties.reset();
  const auto m = attitude_testing::free_motion(Eigen::Vector3d::Zero(), 1, 0.2);
  EXPECT_THROW(nominal_plant(config, m), InputError);
}

// The settling figures are streamed (issue 39: memory must not grow with the
// duration); recomputed here from the stored series of one row a period, as
// the definition reads: settled from the first period after which every
// measurement stays in the band.
TEST(Simulation, StreamedSettlingFiguresMatchTheStoredSeries) {
  const auto config = attitude_testing::study_t_reference();
  auto m = attitude_testing::slew_about_x(5 * kDeg, 0.3, 0.7, 40);
  m.segments.push_back({SegmentType::hold, 40, std::nullopt, "hold"});
  m.controller.dead_band = 0.02 * kDeg;
  m.disturbances.constant_torque_B = Eigen::Vector3d(0.02, -0.01, 0.01);
  const auto r = simulate(config, m, nominal_plant(config, m));
  ASSERT_EQ(r.sample_stride, 1);
  ASSERT_EQ(r.segments.size(), 2u);
  // Row k (k = 0 .. N-1) holds the error measured at the start of period k (the
  // hold keeps the slew's target, so rows and measurements agree across the boundary).
  std::size_t first = 0;
  for (const auto& s : r.segments) {
    const std::size_t n = static_cast<std::size_t>(std::lround(s.duration / r.period));
    double max_all = 0, ss_all = 0;
    std::size_t k = first + n;
    for (std::size_t i = first; i < first + n; ++i) {
      max_all = std::max(max_all, r.error[i]);
      ss_all += r.error[i] * r.error[i];
    }
    while (k > first && r.error[k - 1] <= m.settling_band) --k;
    EXPECT_NEAR(s.max_value, max_all, 1e-15);
    EXPECT_NEAR(s.rms_value, std::sqrt(ss_all / static_cast<double>(n)), 1e-15);
    ASSERT_EQ(s.settled, k < first + n) << s.label;
    if (s.settled) {
      double mx = 0, ss = 0;
      for (std::size_t i = k; i < first + n; ++i) {
        mx = std::max(mx, r.error[i]);
        ss += r.error[i] * r.error[i];
      }
      EXPECT_NEAR(*s.settling_time, static_cast<double>(k - first) * r.period, 1e-12) << s.label;
      EXPECT_NEAR(*s.max_after_settling, mx, 1e-15) << s.label;
      EXPECT_NEAR(*s.rms_after_settling, std::sqrt(ss / static_cast<double>(first + n - k)), 1e-15) << s.label;
    }
    first += n;
  }
  EXPECT_TRUE(r.segments[1].settled);
}

// A loop that diverges (a 7 s period, RK4 at that step once the rates grow)
// is a result: the run ends where the rates leave the physical range, every
// number finite, nothing settled; before, the allocator met a non-finite demand.
TEST(Simulation, ADivergingLoopEndsTheRunAsAFiniteResult) {
  const auto config = attitude_testing::study_t_reference();
  Maneuver m;
  m.controller.gain_mode = GainMode::proportional_gain;
  m.controller.proportional_gain = Eigen::Vector3d::Constant(kStudyTGain);
  m.controller.period = 7.0;
  m.initial_rates_B = Eigen::Vector3d(0.5, 0.2, 0.1);
  m.segments = {{SegmentType::hold, 600, std::nullopt, "hold"}, {SegmentType::hold, 600, std::nullopt, "later"}};
  const auto r = simulate(config, m, nominal_plant(config, m));
  ASSERT_TRUE(r.diverged);
  EXPECT_GT(r.diverged_at, 0);
  EXPECT_LT(r.diverged_at, 600);
  EXPECT_EQ(r.simulated_time, r.diverged_at);
  EXPECT_EQ(r.segments.size(), 1u);  // the later segment never ran
  EXPECT_FALSE(r.segments[0].settled);
  EXPECT_FALSE(r.settling_time.has_value());
  EXPECT_LE(rates_of(r.final_state).norm(), kRunawayRate);
  for (double v : r.final_state) EXPECT_TRUE(std::isfinite(v));
  for (double v : {r.fuel, r.total_on_time, r.max_error, r.final_error}) EXPECT_TRUE(std::isfinite(v));
  EXPECT_EQ(r.time.back(), r.simulated_time);
}

// Every value at the edge of its accepted range runs to a finite result
// (issue 39: no accepted input drives an internal value non-finite).
TEST(Simulation, ValuesAtTheEdgesOfTheirRangesGiveFiniteResults) {
  const auto config = attitude_testing::study_t_reference();
  std::vector<Maneuver> cases;
  const auto base = [] {
    Maneuver m;
    m.controller.gain_mode = GainMode::proportional_gain;
    m.segments = {{SegmentType::slew, 5, axis_angle(Eigen::Vector3d::UnitY(), 3.0), "slew"},
                  {SegmentType::damp, 5, std::nullopt, "damp"}};
    return m;
  };
  for (double k : {kMinGain, kMaxGain}) {
    Maneuver m = base();
    m.controller.proportional_gain = Eigen::Vector3d::Constant(k);
    m.controller.damping_ratio = kMaxDampingRatio;
    m.initial_rates_B = Eigen::Vector3d(kMaxInitialRate, 0, 0);
    cases.push_back(m);
    m.controller.period = kMinControlPeriod;
    m.integration_step = kMinIntegrationStep;
    m.controller.damping_ratio = 0;
    cases.push_back(m);
  }
  for (double wn : {kMinNaturalFrequency, kMaxNaturalFrequency}) {
    Maneuver m = base();
    m.controller.gain_mode = GainMode::natural_frequency;
    m.controller.natural_frequency = wn;
    m.disturbances.thruster_errors = {{config.thrusters[0].name, Eigen::Vector3d(0, 1.5, 0), kMaxThrustError},
                                      {config.thrusters[1].name, Eigen::Vector3d::Zero(), -0.999999}};
    m.disturbances.constant_torque_B = Eigen::Vector3d(1e9, -1e9, 1e9);
    cases.push_back(m);
  }
  for (const auto& m : cases) {
    m.validate(config);  // accepted
    const auto r = simulate(config, m, nominal_plant(config, m));
    for (double v : r.final_state) EXPECT_TRUE(std::isfinite(v));
    for (double v : {r.fuel, r.total_on_time, r.max_error, r.final_error, r.simulated_time}) EXPECT_TRUE(std::isfinite(v));
    for (double v : r.error) ASSERT_TRUE(std::isfinite(v));
    for (const auto& s : r.segments)
      for (double v : {s.max_value, s.rms_value, s.final_value, s.fuel}) EXPECT_TRUE(std::isfinite(v));
  }
}

TEST(Simulation, ValuesOutsideTheirRangesAreRefusedNamingTheField) {
  const auto config = attitude_testing::study_t_reference();
  const auto refused = [&](const std::function<void(Maneuver&)>& edit, const std::string& key) {
    Maneuver m = attitude_testing::slew_about_x(5 * kDeg, 0.3, 0.7, 60);
    edit(m);
    try {
      m.validate(config);
      ADD_FAILURE() << key << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().key, key) << e.what();
    }
  };
  refused([](Maneuver& m) { m.initial_rates_B = Eigen::Vector3d(1e12 * kDeg, 0, 0); }, "initial.rates");
  refused([](Maneuver& m) { m.controller.natural_frequency = 1e-308; }, "controller.natural_frequency");
  refused([](Maneuver& m) { m.controller.period = 5e-324; }, "controller.period");
  refused([](Maneuver& m) { m.integration_step = 1e-9; }, "integration_step");
  refused([](Maneuver& m) { m.monte_carlo.com = 1000; }, "monte_carlo.com");
  refused([&](Maneuver& m) { m.disturbances.thruster_errors = {{config.thrusters[0].name, Eigen::Vector3d::Zero(), 1e9}}; },
          "disturbances.thruster_errors[0].thrust_error");
  refused([](Maneuver& m) { m.segments[0].duration = 1e8; }, "sequence");  // 5e8 periods of 0.2 s
  refused([](Maneuver& m) {
    m.segments[0].duration = 1e6;
    m.sample_interval = 0.2;  // 5e6 rows
  }, "sample_interval");
  refused([](Maneuver& m) {
    m.segments[0].duration = 1e6;
    m.integration_step = 1e-4;  // 1e10 RK4 steps
  }, "integration_step");
}
