// Minimum-norm allocation and the allocation interface.
#include "satlayout/thrusters/pinv_allocator.hpp"

#include <gtest/gtest.h>

#include "allocation_test_support.hpp"

using namespace satlayout;
using namespace satlayout::thrusters;
using namespace satlayout::testing;

TEST(PinvAllocator, EqualsMinimumNormSolutionBeforeClipping) {
  Rng rng(41);
  for (int cfg = 0; cfg < 20; ++cfg) {
    const auto c = random_case(rng, 8);
    PinvAllocator alloc(c.A, c.f_max);
    for (int k = 0; k < 50; ++k) {
      const Eigen::Vector3d M = random_demand(rng, c, 0.5);
      // Reference: F = A^T (A A^T)^-1 M by a different route (LDLT of A A^T).
      const Eigen::VectorXd F_mn = c.A.transpose() * (c.A * c.A.transpose()).ldlt().solve(M);
      const auto r = alloc.allocate(M);
      const Eigen::VectorXd clipped = F_mn.cwiseMax(0.0).cwiseMin(c.f_max);
      EXPECT_LE((r.thrust - clipped).norm(), 1e-9 * (1 + F_mn.norm()));
      EXPECT_LE((r.achieved - c.A * r.thrust).norm(), 1e-12);
      if ((F_mn.array() >= 0).all() && (F_mn.array() <= c.f_max.array()).all()) {
        EXPECT_EQ(r.status, AllocationStatus::exact);
      }
    }
  }
}

TEST(PinvAllocator, ReferenceSetNeedsClippingForEveryDemand) {
  // On A_ref the minimum-norm solution of M = (1, 0, 0) commands -0.25 N on
  // T1 and T3: clipped, half the demand is lost (study T's motivation for
  // redistribution).
  const auto c = example_case("reference-6.yaml");
  PinvAllocator alloc(c.A, c.f_max);
  const auto r = alloc.allocate(Eigen::Vector3d(1, 0, 0));
  Eigen::VectorXd expected(6);
  expected << 0, 0.25, 0, 0.25, 0, 0;
  EXPECT_LE((r.thrust - expected).norm(), 1e-15);
  EXPECT_NEAR(r.error, 0.5, 1e-15);
  EXPECT_EQ(r.status, AllocationStatus::approximate);
}

TEST(PinvAllocator, RankDeficientSetStillAllocates) {
  // Three parallel torque columns: rank 1. The rank-revealing decomposition
  // gives the minimum-norm least-squares answer along that line.
  Eigen::Matrix3Xd A(3, 3);
  A << 1, 2, 3, 0, 0, 0, 0, 0, 0;
  PinvAllocator alloc(A, Eigen::VectorXd::Constant(3, 10));
  const auto r = alloc.allocate(Eigen::Vector3d(14, 1, 0));
  EXPECT_LE((r.thrust - Eigen::Vector3d(1, 2, 3)).norm(), 1e-12);
  EXPECT_NEAR(r.error, 1, 1e-12);
}

TEST(AllocationInterface, MethodsByNameAndBadArguments) {
  EXPECT_EQ(parse_enum<AllocationMethod>("lp"), AllocationMethod::lp);
  EXPECT_EQ(enum_name(AllocationMethod::redistributed), "redistributed");
  EXPECT_THROW(parse_enum<AllocationMethod>("qp"), std::invalid_argument);
  const Eigen::Matrix3Xd A = Eigen::Matrix3Xd::Identity(3, 3);
  for (auto m : {AllocationMethod::pinv, AllocationMethod::redistributed, AllocationMethod::lp}) {
    EXPECT_THROW(make_allocator(m, A, Eigen::VectorXd::Ones(2)), std::invalid_argument);
    EXPECT_THROW(make_allocator(m, A, -Eigen::VectorXd::Ones(3)), std::invalid_argument);
    EXPECT_THROW(make_allocator(m, Eigen::Matrix3Xd::Zero(3, kMaxThrusters + 1),
                                Eigen::VectorXd::Ones(kMaxThrusters + 1)),
                 std::invalid_argument);
    const auto a = make_allocator(m, A, Eigen::VectorXd::Ones(3));
    EXPECT_EQ(a->method(), m);
    EXPECT_THROW(a->allocate(Eigen::Vector3d(std::nan(""), 0, 0)), std::invalid_argument);
    // Identity torque matrix, unit bounds: (0.5, 0.2, 0.1) is exact for every method.
    const auto r = a->allocate(Eigen::Vector3d(0.5, 0.2, 0.1));
    EXPECT_EQ(r.status, AllocationStatus::exact) << enum_name(m);
    EXPECT_LE(r.error, 1e-15);
  }
}

TEST(AllocationInterface, EveryMethodStaysInsideTheBounds) {
  Rng rng(42);
  for (int cfg = 0; cfg < 20; ++cfg) {
    const auto c = random_case(rng, 4 + static_cast<int>(uniform_index(rng, 13)));
    for (auto m : {AllocationMethod::pinv, AllocationMethod::redistributed, AllocationMethod::lp}) {
      const auto a = make_allocator(m, c.A, c.f_max);
      for (int k = 0; k < 100; ++k) {
        const auto r = a->allocate(random_demand(rng, c, 1.5));
        EXPECT_TRUE((r.thrust.array() >= 0).all() && (r.thrust.array() <= c.f_max.array()).all());
      }
    }
  }
}
