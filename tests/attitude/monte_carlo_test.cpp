// Monte Carlo: deterministic for a seed whatever the thread count; dispersions as stated.
#include "satlayout/attitude/monte_carlo.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "attitude_test_support.hpp"

using namespace satlayout;
using namespace satlayout::attitude;

namespace {
constexpr double kDeg = std::numbers::pi / 180;

void expect_same(const MonteCarloResult& a, const MonteCarloResult& b) {
  ASSERT_EQ(a.cases.size(), b.cases.size());
  for (std::size_t k = 0; k < a.cases.size(); ++k) {
    EXPECT_EQ(a.cases[k].seed, b.cases[k].seed);
    EXPECT_EQ(a.cases[k].fuel, b.cases[k].fuel) << k;
    EXPECT_EQ(a.cases[k].pulses, b.cases[k].pulses) << k;
    EXPECT_EQ(a.cases[k].final_error, b.cases[k].final_error) << k;
    EXPECT_EQ(a.cases[k].com_offset_B, b.cases[k].com_offset_B) << k;
  }
  EXPECT_EQ(a.fuel.p99, b.fuel.p99);
}
}  // namespace

TEST(MonteCarlo, SameSeedSameResultsOnOneAndTwoThreads) {
  const auto config = attitude_testing::study_t_reference();
  auto m = attitude_testing::slew_about_x(5 * kDeg, 0.3, 0.7, 30);
  MonteCarloOptions o;
  o.cases = 12;
  o.seed = 42;
  o.threads = 1;
  const auto one = run_monte_carlo(config, m, o);
  o.threads = 2;
  const auto two = run_monte_carlo(config, m, o);
  expect_same(one, two);
  // The cases differ from each other (the dispersions act) ...
  EXPECT_NE(one.cases[0].fuel, one.cases[1].fuel);
  // ... and another seed gives other numbers.
  o.seed = 43;
  EXPECT_NE(run_monte_carlo(config, m, o).cases[0].fuel, one.cases[0].fuel);
  EXPECT_EQ(one.fuel.count, 12);
}

TEST(MonteCarlo, DispersionsFollowTheirSigmas) {
  const auto config = attitude_testing::study_t_reference();
  const auto m = attitude_testing::slew_about_x(5 * kDeg, 0.3, 0.7, 1);
  const Plant nominal = nominal_plant(config, m);
  MonteCarloSigmas s;
  s.inertia = 0.05;
  s.com = 0.01;
  s.misalignment = 0.5 * kDeg;
  s.thrust = 0.02;
  std::vector<double> com_x, scale_y, thrust0, tilt0;
  for (int k = 0; k < 4000; ++k) {
    MonteCarloCase c;
    const Plant p = dispersed_plant(config, nominal, s, case_seed(7, k), c);
    com_x.push_back(p.com_B.x());
    scale_y.push_back(p.inertia_C(1, 1) / nominal.inertia_C(1, 1));
    thrust0.push_back(p.thrust[0] / nominal.thrust[0] - 1);
    tilt0.push_back(std::acos(std::clamp(p.thrust_dir_B[0].dot(nominal.thrust_dir_B[0]), -1.0, 1.0)));
    EXPECT_NEAR(p.thrust_dir_B[0].norm(), 1, 1e-14);
  }
  // 4000 samples: the sample 1σ is within ~5 % of the true one.
  EXPECT_NEAR(distribution_of(com_x).std_dev, 0.01, 0.0006);
  EXPECT_NEAR(distribution_of(com_x).mean, 0, 0.0005);
  EXPECT_NEAR(distribution_of(scale_y).std_dev, 0.05, 0.003);
  EXPECT_NEAR(distribution_of(thrust0).std_dev, 0.02, 0.0012);
  // Tilt = |two normal components|: Rayleigh, mean σ sqrt(π/2).
  EXPECT_NEAR(distribution_of(tilt0).mean, 0.5 * kDeg * std::sqrt(std::numbers::pi / 2), 0.03 * kDeg);
}

TEST(MonteCarlo, PercentilesByNearestRank) {
  std::vector<double> v;
  for (int k = 1; k <= 200; ++k) v.push_back(201 - k);
  const auto d = distribution_of(v);
  EXPECT_EQ(d.p99, 198);
  EXPECT_EQ(d.p50, 100);
  EXPECT_EQ(d.min, 1);
  EXPECT_EQ(d.max, 200);
  EXPECT_NEAR(d.mean, 100.5, 1e-12);
}
