// The optimiser's inner loops must not touch the heap: a budget's flights
// (record off) and the force-and-torque allocation's fast path. This binary
// replaces the global operator new to count calls.
#include <gtest/gtest.h>

#include "propulsion_test_support.hpp"
#include "satlayout/propulsion/mission_profile_reader.hpp"
#include "satlayout/propulsion/propellant_budget.hpp"
#include "satlayout/thrusters/force_torque_allocation.hpp"
#include "../support/heap_counter.hpp"

using namespace satlayout;
using namespace satlayout::propulsion;

TEST(PropellantBudgetNoHeap, FlightsDoNotAllocate) {
  const long at_start = satlayout::testing::heap_allocations();
  const PropellantBudget budget(
      read_mission_profile_file(std::string(SATLAYOUT_SOURCE_DIR) + "/examples/propulsion/geo-comsat-15y.yaml"));
  EXPECT_GT(satlayout::testing::heap_allocations(), at_start) << "the counter must see the set-up's allocations";
  LifetimeBudget out;
  budget.evaluate(satlayout::testing::example_thrusters("geo-12-sk.yaml"), out, {false});
  ASSERT_EQ(out.status, BudgetStatus::ok);
  const double P = out.loaded_propellant;
  const long before = satlayout::testing::heap_allocations();
  double left = 0;
  for (int k = 0; k < 20; ++k) left += budget.fly(P * (0.9 + 0.01 * k), out, false);
  EXPECT_EQ(satlayout::testing::heap_allocations() - before, 0);
  EXPECT_TRUE(std::isfinite(left));
}

TEST(PropellantBudgetNoHeap, ForceTorqueAllocationFastPathDoesNotAllocate) {
  const auto config = satlayout::testing::example_thrusters("geo-12-sk.yaml");
  thrusters::ForceTorqueAllocator alloc(config, config.com_B.back());
  thrusters::ForceTorqueResult r;
  int exact = 0;
  const long before = satlayout::testing::heap_allocations();
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d u(std::cos(0.1 * k), std::sin(0.1 * k), 0.3);
    alloc.allocate_burn(u, 0.1, r);
    exact += r.status == thrusters::AllocationStatus::exact;
    alloc.allocate({u * 3, Eigen::Vector3d(0.1, -0.2, 0.05), 0.1}, r);
    exact += r.status == thrusters::AllocationStatus::exact;
  }
  EXPECT_EQ(satlayout::testing::heap_allocations() - before, 0);
  EXPECT_EQ(alloc.fallbacks(), 0);
  EXPECT_GT(exact, 0);  // the loop did real work
}
