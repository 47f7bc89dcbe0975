// The allocation and firing loops must not touch the heap: this test binary
// replaces the global operator new to count calls, then runs every method
// (lp on its fast path) over random demands.
#include <gtest/gtest.h>

#include "allocation_test_support.hpp"
#include "satlayout/thrusters/firing.hpp"
#include "../support/heap_counter.hpp"

using namespace satlayout;
using namespace satlayout::thrusters;
using namespace satlayout::testing;

TEST(AllocationNoHeap, AllocateAndFireDoNotAllocate) {
  Rng rng(51);
  const auto c = example_case("geo-12.yaml");
  std::vector<Eigen::Vector3d> demands(2000);
  for (auto& m : demands) m = random_demand(rng, c);
  const Eigen::VectorXd mdot = Eigen::VectorXd::Constant(12, 3.5e-3), tmin = Eigen::VectorXd::Constant(12, 3e-3);
  for (auto method : {AllocationMethod::pinv, AllocationMethod::redistributed, AllocationMethod::lp}) {
    const long at_start = satlayout::testing::heap_allocations();
    const auto alloc = make_allocator(method, c.A, c.f_max);
    EXPECT_GT(satlayout::testing::heap_allocations(), at_start) << "the counter must see the set-up's allocation";
    Firing firing(c.A, c.f_max, mdot, tmin, 0.2, MinOnTimePolicy::carry);
    AllocationResult r;
    FiringResult f;
    int exact = 0;
    const long before = satlayout::testing::heap_allocations();
    for (const auto& m : demands) {
      alloc->allocate(m, r);
      firing.fire(r.thrust, f);
      exact += r.status == AllocationStatus::exact;
    }
    EXPECT_EQ(satlayout::testing::heap_allocations() - before, 0) << enum_name(method);
    if (method != AllocationMethod::pinv) {
      EXPECT_GT(exact, 0);  // the loop did real work, not only early exits
    }
  }
}
