// The simulation's run loop must not touch the heap: this test binary counts
// calls to the global operator new and checks that a 10x longer hold (with
// disturbances, allocation and firing every period) allocates exactly as
// often as a short one: only the set-up allocates.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "attitude_test_support.hpp"
#include "satlayout/attitude/simulation.hpp"

namespace {
std::atomic<long> g_news{0};
}  // namespace

// The replacements pair malloc with free, which GCC cannot see through
// (a false -Wmismatched-new-delete).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  ++g_news;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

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
      const long before = g_news.load();
      const auto r = simulate(config, m, plant, o);
      EXPECT_GT(r.pulses, 10);
      return g_news.load() - before;
    };
    const long short_run = count(60);
    EXPECT_EQ(count(600), short_run) << thrusters::to_string(method);
  }
}
