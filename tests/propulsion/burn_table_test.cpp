// The burn table: the canted pair fired at η = cos θ, off-pulsing about an
// offset CoM with commanded and fired side by side, the min-on-time policies,
// the interpolation in fill.
#include "satlayout/propulsion/burn_table.hpp"

#include <gtest/gtest.h>

#include "propulsion_test_support.hpp"

#include <cmath>
#include <numbers>

using namespace satlayout;
using namespace satlayout::propulsion;
using namespace satlayout::testing;
using thrusters::AllocationStatus;
using thrusters::MinOnTimePolicy;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

std::array<bool, kBurnDirections> only(BurnDirection d) {
  std::array<bool, kBurnDirections> a{};
  a[static_cast<int>(d)] = true;
  return a;
}

std::array<bool, kBurnDirections> all() { return {true, true, true, true}; }

ComAtFill fixed(const Eigen::Vector3d& c) {
  return [c](double) { return c; };
}

}  // namespace

TEST(BurnTable, CantedPairFiresAtCosTheta) {
  const double theta = 20 * kDeg;
  const auto config = canted_north_pair(theta);
  BurnTable table;
  table.build(config, fixed(Eigen::Vector3d::Zero()), {}, only(BurnDirection::north));
  EXPECT_TRUE(table.has(BurnDirection::north));
  EXPECT_FALSE(table.has(BurnDirection::south));
  for (int s = 0; s < table.samples(); ++s) {
    const auto& p = table.pattern(BurnDirection::north, s);
    ASSERT_EQ(p.status, AllocationStatus::exact);
    EXPECT_NEAR(p.fired_efficiency, std::cos(theta), 1e-15);
    EXPECT_NEAR(p.commanded_efficiency, std::cos(theta), 1e-15);
    EXPECT_NEAR(p.along, 20 * std::cos(theta), 1e-12);
    EXPECT_NEAR(p.mass_flow, 2 * 3.5e-3, 1e-15);
    // c_eff = c cos θ: the rocket equation's exhaust velocity for this burn.
    EXPECT_NEAR(p.exhaust_velocity, 10 / 3.5e-3 * std::cos(theta), 1e-9);
    EXPECT_NEAR(p.fired_torque_B.norm(), 0, 1e-12);
    EXPECT_EQ(p.thrusters_fired, 2);
    EXPECT_NEAR(p.fired_on_time.sum(), 0.4, 1e-15);  // both on for the whole period
  }
  const auto pt = table.at(BurnDirection::north, 0.37);
  EXPECT_TRUE(pt.attainable);
  EXPECT_NEAR(pt.efficiency, std::cos(theta), 1e-15);
  EXPECT_FALSE(table.at(BurnDirection::south, 0.37).attainable);
}

TEST(BurnTable, PairCannotBurnSouthOrEast) {
  BurnTable table;
  table.build(canted_north_pair(20 * kDeg), fixed(Eigen::Vector3d::Zero()), {}, all());
  EXPECT_EQ(table.pattern(BurnDirection::south, 0).status, AllocationStatus::unattainable);
  EXPECT_FALSE(table.at(BurnDirection::south, 0.5).attainable);
  EXPECT_FALSE(table.at(BurnDirection::east, 0.5).attainable);
  EXPECT_TRUE(table.at(BurnDirection::north, 0.5).attainable);
}

TEST(BurnTable, OffPulsingAboutAnOffsetCom) {
  // geo-12-sk's north pair about a CoM 2 cm above the centre: its thrust
  // passes below the CoM, a corner thruster on the -Z face is off-pulsed to
  // hold the roll, and its force (radial, not north) lowers the efficiency.
  const auto config = example_thrusters("geo-12-sk.yaml");
  BurnTableOptions opt;
  opt.max_parasitic_ratio = 0.1;
  BurnTable table;
  table.build(config, fixed(Eigen::Vector3d(0, 0, 0.02)), opt, only(BurnDirection::north));
  const auto& p = table.pattern(BurnDirection::north, 0);
  ASSERT_EQ(p.status, AllocationStatus::exact);
  EXPECT_LT(p.commanded_thrust.minCoeff(), 10);
  EXPECT_NEAR(p.commanded_thrust.maxCoeff(), 10, 1e-12);
  int off_pulsed = 0;
  for (Eigen::Index i = 0; i < p.commanded_on_time.size(); ++i)
    off_pulsed += p.commanded_on_time[i] > 0 && p.commanded_on_time[i] < 0.2 - 1e-12;
  EXPECT_GE(off_pulsed, 1);
  EXPECT_LT(p.fired_efficiency, std::cos(20 * kDeg));
  EXPECT_GT(p.fired_efficiency, 0.5);
  // Every commanded on-time here is above t_min: fired = commanded, torque held.
  EXPECT_NEAR((p.fired_on_time - p.commanded_on_time).cwiseAbs().maxCoeff(), 0, 1e-15);
  EXPECT_NEAR(p.fired_torque_B.norm(), 0, 1e-9);
}

TEST(BurnTable, MinimumOnTimeLeavesTorqueAndCarryAveragesIt) {
  // A CoM 0.2 mm above the centre: the balancing pulse is far below 3 ms.
  const auto config = example_thrusters("geo-12-sk.yaml");
  const ComAtFill com = fixed(Eigen::Vector3d(0, 0, 0.0002));
  double torque[3] = {0, 0, 0};
  int k = 0;
  for (const auto policy : {MinOnTimePolicy::drop, MinOnTimePolicy::round_up, MinOnTimePolicy::carry}) {
    BurnTableOptions opt;
    opt.min_on_time = policy;
    opt.carry_periods = 2000;
    BurnTable table;
    table.build(config, com, opt, only(BurnDirection::north));
    const auto& p = table.pattern(BurnDirection::north, 0);
    ASSERT_EQ(p.status, AllocationStatus::exact);
    double smallest = 1;
    for (Eigen::Index i = 0; i < p.commanded_on_time.size(); ++i)
      if (p.commanded_on_time[i] > 0) smallest = std::min(smallest, p.commanded_on_time[i]);
    ASSERT_LT(smallest, 3e-3);  // the case this test is about
    torque[k++] = p.fired_torque_B.norm();
    if (policy == MinOnTimePolicy::carry)  // the window's mean is within t_min / window of the command
      EXPECT_LE((p.fired_on_time - p.commanded_on_time).cwiseAbs().maxCoeff(), 3e-3 / 2000 + 1e-15);
    else
      EXPECT_GT((p.fired_on_time - p.commanded_on_time).cwiseAbs().maxCoeff(), 1e-5);
  }
  EXPECT_GT(torque[0], 1e-4);              // drop: the balancing pulse is lost
  EXPECT_GT(torque[1], 1e-4);              // round_up: too much of it
  EXPECT_LT(torque[2], 0.05 * torque[0]);  // carry: held on average
}

TEST(BurnTable, InterpolatesLinearlyInFill) {
  const auto config = example_thrusters("geo-12-sk.yaml");
  BurnTableOptions opt;
  opt.max_parasitic_ratio = 0.1;
  opt.samples = 3;
  BurnTable table;
  table.build(config, [](double f) { return Eigen::Vector3d(0.04 * (1 - f), 0, 0); }, opt, all());
  EXPECT_NEAR(table.fill(1), 0.5, 0);
  EXPECT_NEAR(table.com(2).x(), 0, 1e-15);
  const auto& a = table.pattern(BurnDirection::north, 0);
  const auto& b = table.pattern(BurnDirection::north, 1);
  const auto pt = table.at(BurnDirection::north, 0.25);
  ASSERT_TRUE(pt.attainable);
  EXPECT_NEAR(pt.along, 0.5 * (a.along + b.along), 1e-12);
  EXPECT_NEAR(pt.mass_flow, 0.5 * (a.mass_flow + b.mass_flow), 1e-15);
  EXPECT_NEAR(pt.exhaust_velocity, pt.along / pt.mass_flow, 1e-9);
  EXPECT_NEAR(table.com_at(0.25).x(), 0.03, 1e-15);
  EXPECT_NEAR(table.at(BurnDirection::north, -1).along, a.along, 0);  // clamped to [0, 1]
}

TEST(BurnTable, RejectsBadOptions) {
  BurnTable table;
  BurnTableOptions opt;
  opt.samples = 1;
  EXPECT_THROW(table.build(canted_north_pair(0.1), fixed(Eigen::Vector3d::Zero()), opt, all()), std::invalid_argument);
  opt.samples = BurnTable::kMaxSamples + 1;
  EXPECT_THROW(table.build(canted_north_pair(0.1), fixed(Eigen::Vector3d::Zero()), opt, all()), std::invalid_argument);
}
