// The simulation's run loop must not touch the heap: this test binary counts
// calls to the global operator new and checks that a 10x longer hold (with
// disturbances, allocation and firing every period) allocates exactly as
// often as a short one: only the set-up allocates.
#include <gtest/gtest.h>

#include "attitude_test_support.hpp"
#include "satlayout/attitude/simulation.hpp"
#include "../support/heap_counter.hpp"

using namespace satlayout;
using namespace satlayout::attitude;

TEST(SimulationNoHeap, RunLoopDoesNotAllocate) {
  const auto config = attitude_testing::study_t_reference();
  for (auto method : {thrusters::AllocationMethod::pinv, thrusters::AllocationMethod::redistributed,
                      thrusters::AllocationMethod::lp}) {
    Maneuver m;
    m.controller.gain_mode = GainMode::proportional_gain;
    m.controller.proportional_gain = Eigen::Vector3d::Constant(kStudyTGain);
    m.controller.allocation = method;
    m.disturbances.gravity_gradient = true;
    m.disturbances.solar_pressure = true;
    m.disturbances.constant_torque_B = Eigen::Vector3d(0.05, -0.03, 0.02);  // keeps the thrusters busy
    m.initial_rates_B = Eigen::Vector3d(0.01, 0, -0.01);
    const Plant plant = nominal_plant(config, m);
    SimulationOptions o;
    o.record_timeseries = false;
    const auto count = [&](double duration) {
      m.segments = {{SegmentType::hold, duration, std::nullopt, "hold"}};
      const long before = satlayout::testing::heap_allocations();
      const auto r = simulate(config, m, plant, o);
      EXPECT_GT(r.pulses, 10);
      return satlayout::testing::heap_allocations() - before;
    };
    const long short_run = count(60);
    EXPECT_GT(short_run, 0) << "the counter must see the set-up's allocations";
    EXPECT_EQ(count(600), short_run) << enum_name(method);
  }
}

// Issue 39: memory does not grow with the duration of a run. A coast ten
// times longer, with its timeseries recorded, asks for exactly as many bytes:
// the settling statistics are streamed, the timeseries keeps about 20 000
// rows whatever the duration.
TEST(SimulationNoHeap, MemoryDoesNotGrowWithTheDuration) {
  const auto config = attitude_testing::study_t_reference();
  Maneuver m;
  m.controller.enabled = false;
  m.controller.period = 1.0;
  m.initial_rates_B = Eigen::Vector3d(0.001, -0.002, 0.0005);
  m.disturbances.gravity_gradient = true;
  const Plant plant = nominal_plant(config, m);
  const auto bytes = [&](double duration) {
    m.segments = {{SegmentType::coast, duration, std::nullopt, "coast"}};
    const long long before = satlayout::testing::heap_bytes();
    const auto r = simulate(config, m, plant);
    EXPECT_EQ(r.time.size(), static_cast<std::size_t>(kDefaultTimeseriesRows) + 1);
    return satlayout::testing::heap_bytes() - before;
  };
  const long long short_run = bytes(2e4);
  EXPECT_GT(short_run, 0);
  EXPECT_EQ(bytes(2e5), short_run);
}
