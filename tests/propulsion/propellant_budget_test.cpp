// The lifetime propellant budget: closed forms for the apogee raise, for
// north-south burns at η = cos θ, for wheel unloading (momentum / (arm · c));
// the example mission's invariants (lines add up, residual left, mass history,
// tanks); unattainable burns; convergence in the fill samples.
#include "satlayout/propulsion/propellant_budget.hpp"

#include <gtest/gtest.h>

#include "propulsion_test_support.hpp"
#include "satlayout/propulsion/geo_orbit.hpp"
#include "satlayout/propulsion/mission_profile_reader.hpp"

#include <cmath>
#include <numbers>

using namespace satlayout;
using namespace satlayout::propulsion;
using namespace satlayout::testing;

namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kIsp = 10 / 3.5e-3;  // the test thrusters' exhaust velocity [m/s]

// A mission with no station keeping: no inclination drift, 75.1°E in a
// +-0.5 deg box, an east-west cycle longer than the life.
MissionProfile quiet_mission(double lifetime) {
  MissionProfile m;
  m.lifetime = lifetime;
  m.dry_mass = 1000;
  auto& sk = m.station_keeping;
  sk.longitude = 75.1 * kDeg;
  sk.inclination_drift.model = InclinationDriftModel::constant;
  sk.inclination_drift.rate = 0;
  sk.longitude_box = 0.5 * kDeg;
  sk.east_west_cycle = kJulianYear;
  m.propellant.residual = 0.02;
  return m;
}

// Load P that leaves the residual r P after burning a total ΔV at exhaust
// velocity c from the dry mass d: (d + P) e^-x = d + r P, x = ΔV / c.
double closed_form_load(double dry, double delta_v, double c, double r) {
  const double q = std::exp(-delta_v / c);
  return dry * (1 - q) / (q - r);
}

MissionProfile example(const std::string& file) {
  return read_mission_profile_file(std::string(SATLAYOUT_SOURCE_DIR) + "/examples/propulsion/" + file);
}

double sum_lines(const LifetimeBudget& b) {
  double s = 0;
  for (std::size_t c = 0; c + 1 < b.lines.size(); ++c) s += b.lines[c].propellant;  // all but the residual
  return s;
}

}  // namespace

TEST(PropellantBudget, ApogeeRaiseAloneIsTheRocketEquation) {
  MissionProfile m = quiet_mission(0.5 * kJulianYear);
  m.apogee_raise = ApogeeRaise{1500, 321 * kStandardGravity, 0.99, 0.02};
  const PropellantBudget budget(m);
  EXPECT_TRUE(budget.plan().events.empty());
  LifetimeBudget out;
  budget.evaluate(canted_north_pair(0.2), out);
  ASSERT_EQ(out.status, BudgetStatus::ok);
  const double P = closed_form_load(1000, 1500 * 1.02, 321 * kStandardGravity * 0.99, 0.02);
  EXPECT_NEAR(out.loaded_propellant, P, 1e-9 * P);
  EXPECT_NEAR(out.lines[0].propellant, P * 0.98, 1e-9 * P);
  EXPECT_NEAR(out.lines[static_cast<int>(BudgetCategory::residual)].propellant, 0.02 * P, 1e-9 * P);
  EXPECT_NEAR(out.launch_mass, 1000 + P, 1e-9 * P);
  EXPECT_NEAR(out.lines[0].delta_v_flown, 1530, 1e-12);
  EXPECT_NEAR(out.lines[0].efficiency(), 0.99, 1e-15);
}

TEST(PropellantBudget, NorthSouthBurnsAtCosTheta) {
  // 0.9 deg/yr for 0.9 yr, a burn every 14 days by the canted pair: every
  // burn at c cos θ, so the load has the closed form with the summed ΔV.
  const double theta = 25 * kDeg;
  MissionProfile m = quiet_mission(0.9 * kJulianYear);
  auto& sk = m.station_keeping;
  sk.inclination_drift.rate = 0.9 * kDeg / kJulianYear;
  sk.north_south_cycle = 14 * kDay;
  sk.north_south_thrust = NorthSouthThrust::north;
  sk.north_south_margin = 0.05;
  const PropellantBudget budget(m);
  LifetimeBudget out;
  budget.evaluate(canted_north_pair(theta), out);
  ASSERT_EQ(out.status, BudgetStatus::ok) << enum_name(out.status);
  const int burns = static_cast<int>(0.9 * kJulianYear / (14 * kDay));
  const double dv = plane_change_delta_v(0.9 * kDeg * 14 / 365.25);  // ΔV = v Δi per burn (2 v sin(Δi/2))
  const auto& ns = out.lines[static_cast<int>(BudgetCategory::north_south)];
  EXPECT_EQ(ns.burns, burns);
  EXPECT_NEAR(ns.delta_v, burns * dv, 1e-9);
  EXPECT_NEAR(ns.efficiency(), std::cos(theta), 1e-12);
  const double P = closed_form_load(1000, burns * dv * 1.05, kIsp * std::cos(theta), 0.02);
  EXPECT_NEAR(out.loaded_propellant, P, 1e-9 * P);
  ASSERT_EQ(out.burn_log.size(), static_cast<std::size_t>(burns));
  for (const auto& b : out.burn_log) {
    EXPECT_EQ(b.direction, BurnDirection::north);
    EXPECT_NEAR(b.efficiency, std::cos(theta), 1e-12);
    EXPECT_NEAR(b.duration, b.propellant / 7e-3, 1e-9);  // both thrusters full on, 3.5 g/s each
    EXPECT_NEAR(b.wheel_momentum, 0, 1e-9);
    const auto& p = out.burns.pattern(b.direction, b.sample);  // the thrusters it used
    EXPECT_NEAR(std::abs(p.fill - b.fill), 0, 0.5 / (out.burns.samples() - 1) + 1e-12);
    EXPECT_EQ(p.thrusters_fired, 2);
  }
}

TEST(PropellantBudget, UnloadingIsMomentumOverArmTimesExhaustVelocity) {
  // A couple about X: thrusters at y = +-1 m pushing +Z and -Z, each on a
  // 1 m arm. 2 N*m*s a day for a year, 10 % margin.
  thrusters::ThrusterConfig c;
  for (const double side : {1.0, -1.0}) {
    thrusters::Thruster t;
    t.name = side > 0 ? "P" : "M";
    t.position_B = Eigen::Vector3d(0, side, 0);
    t.direction_B = Eigen::Vector3d(0, 0, side);
    t.max_thrust = 10;
    t.isp = kIsp;
    t.min_on_time = 3e-3;
    c.thrusters.push_back(t);
  }
  thrusters::validate(c);
  const double H = 2 * 365.25 * 1.1;  // [N*m*s] over the life, with the margin
  for (const bool automatic : {true, false}) {
    MissionProfile m = quiet_mission(kJulianYear * (1 - 1e-9));
    TorqueLine u;
    u.momentum_per_day = 2;
    u.margin = 0.1;
    u.threshold = 10;
    if (automatic)
      u.axis_B = Eigen::Vector3d::UnitX();  // the arm from the allocation
    else
      u.lever_arm = 1;
    m.unloading = u;
    const PropellantBudget budget(m);
    LifetimeBudget out;
    budget.evaluate(c, out);
    ASSERT_EQ(out.status, BudgetStatus::ok);
    const auto& line = out.lines[static_cast<int>(BudgetCategory::unloading)];
    EXPECT_NEAR(line.momentum, H * (1 - 1e-9), 1e-6);
    EXPECT_NEAR(line.propellant, H / (1.0 * kIsp), 1e-6 * H / kIsp) << automatic;
    EXPECT_EQ(line.burns, static_cast<int>(H * (1 - 1e-9) / 10));  // unloadings at 10 N*m*s
    EXPECT_NEAR(out.loaded_propellant, line.propellant / 0.98, 1e-9);
  }
}

TEST(PropellantBudget, Geo12CannotKeepStation) {
  // geo-12 pushes in its XZ plane only (no north or south force) and its
  // east-west thrusters are canted 10 deg with a pitch torque that only +Z
  // thrust can balance: every station-keeping burn is unattainable. The
  // budget stops at the first one (east-west here: its cycle is shorter).
  const PropellantBudget budget(example("geo-comsat-15y.yaml"));
  LifetimeBudget out;
  budget.evaluate(example_thrusters("geo-12.yaml"), out);
  EXPECT_EQ(out.status, BudgetStatus::unattainable_burn);
  EXPECT_EQ(out.failing_line, BudgetCategory::east_west);
  EXPECT_LT(out.failing_time, 30 * kDay);
  for (const auto d : kAllBurnDirections) EXPECT_FALSE(out.burns.at(d, 1.0).attainable) << enum_name(d);
}

TEST(PropellantBudget, ExampleMissionAddsUp) {
  const MissionProfile m = example("geo-comsat-15y.yaml");
  const PropellantBudget budget(m);
  LifetimeBudget out;
  budget.evaluate(example_thrusters("geo-12-sk.yaml"), out);
  ASSERT_EQ(out.status, BudgetStatus::ok) << enum_name(out.status) << " " << enum_name(out.failing_line);
  // The lines add up to what was burnt; the residual is what is left.
  EXPECT_NEAR(sum_lines(out), out.usable_propellant, 1e-9 * out.usable_propellant);
  EXPECT_NEAR(out.lines[static_cast<int>(BudgetCategory::residual)].propellant, 0.02 * out.loaded_propellant,
              1e-8 * out.loaded_propellant);
  EXPECT_NEAR(out.launch_mass, m.dry_mass + out.loaded_propellant, 1e-9);
  EXPECT_NEAR(out.end_of_life_mass, m.dry_mass + 0.02 * out.loaded_propellant, 1e-6);
  // North-south: v Δi over the life, 0.75-0.95 deg/yr; about 95 % of the station-keeping ΔV.
  const auto& ns = out.lines[static_cast<int>(BudgetCategory::north_south)];
  const auto& ew = out.lines[static_cast<int>(BudgetCategory::east_west)];
  EXPECT_GT(ns.delta_v, 15 * 40.0);
  EXPECT_LT(ns.delta_v, 15 * 51.0);
  EXPECT_GT(ns.delta_v / (ns.delta_v + ew.delta_v), 0.9);
  // East-west: at least the drift part, 1.84 m/s/yr at 30°E.
  EXPECT_GT(ew.delta_v, 0.95 * 1.84 * 15);
  EXPECT_NEAR(out.lines[static_cast<int>(BudgetCategory::disposal)].delta_v, 10.94, 0.01);
  // Efficiency: cos 20 deg at most for north-south, the east-west pair at sin 20 deg or less.
  EXPECT_LE(ns.efficiency(), std::cos(20 * kDeg) + 1e-12);
  EXPECT_GT(ns.efficiency(), 0.85);
  EXPECT_LE(ew.efficiency(), std::sin(20 * kDeg) + 1e-12);
  // Mass history: from launch to end of life, never up; fill from 1 to the residual.
  ASSERT_GT(out.mass_history.size(), 100u);
  EXPECT_NEAR(out.mass_history.front().mass, out.launch_mass, 1e-9);
  EXPECT_NEAR(out.mass_history.front().fill, 1, 1e-15);
  EXPECT_NEAR(out.mass_history.back().fill, 0.02, 1e-8);
  for (std::size_t i = 1; i < out.mass_history.size(); ++i) {
    EXPECT_LE(out.mass_history[i].mass, out.mass_history[i - 1].mass + 1e-12);
    EXPECT_GE(out.mass_history[i].time, out.mass_history[i - 1].time);
  }
  // Tanks: the mixture ratio, densities and ullage.
  const auto& t = out.tanks;
  EXPECT_NEAR(t.oxidiser_mass / t.fuel_mass, 1.65, 1e-12);
  EXPECT_NEAR(t.oxidiser_mass + t.fuel_mass, out.loaded_propellant, 1e-9);
  EXPECT_NEAR(t.oxidiser_volume, t.oxidiser_mass / 1440 / 0.95, 1e-12);
  EXPECT_NEAR(t.fuel_tank_volume, t.fuel_mass / 875 / 0.95, 1e-12);
  // Every burn in the log, each line's count.
  int burns = 0;
  for (std::size_t c = 0; c < 5; ++c) burns += out.lines[c].burns;
  ASSERT_EQ(out.maneuver_lines.size(), 1u);
  EXPECT_EQ(out.maneuver_lines[0].burns, out.lines[static_cast<int>(BudgetCategory::maneuvers)].burns);
  EXPECT_EQ(out.maneuver_lines[0].propellant, out.lines[static_cast<int>(BudgetCategory::maneuvers)].propellant);
  EXPECT_EQ(static_cast<int>(out.burn_log.size()) + 1, burns);  // + the apogee engine's
}

TEST(PropellantBudget, RecordingDoesNotChangeTheBudget) {
  const PropellantBudget budget(example("geo-comsat-15y.yaml"));
  const auto config = example_thrusters("geo-12-sk.yaml");
  LifetimeBudget a, b;
  budget.evaluate(config, a, {true});
  budget.evaluate(config, b, {false});
  EXPECT_EQ(a.loaded_propellant, b.loaded_propellant);
  EXPECT_TRUE(b.mass_history.empty());
  EXPECT_TRUE(b.burn_log.empty());
}

TEST(PropellantBudget, FillSamplesConverge) {
  MissionProfile m = example("geo-60w-12y.yaml");
  const auto config = example_thrusters("geo-12-sk.yaml");
  double load[2];
  int k = 0;
  for (const int samples : {5, 33}) {
    m.allocation_samples = samples;
    const PropellantBudget budget(m);
    LifetimeBudget out;
    budget.evaluate(config, out, {false});
    ASSERT_EQ(out.status, BudgetStatus::ok) << enum_name(out.status) << " " << enum_name(out.failing_line);
    load[k++] = out.loaded_propellant;
  }
  EXPECT_NEAR(load[0], load[1], 1e-3 * load[1]);
}

TEST(PropellantBudget, FlyingWithAFixedLoad) {
  const PropellantBudget budget(example("geo-comsat-15y.yaml"));
  LifetimeBudget out;
  budget.evaluate(example_thrusters("geo-12-sk.yaml"), out, {false});
  const double P = out.loaded_propellant;
  // The sized load leaves exactly the residual; more leaves more, less runs out.
  EXPECT_NEAR(budget.fly(P, out, false), 0.02 * P, 1e-8 * P);
  EXPECT_GT(budget.fly(1.1 * P, out, false), 0.02 * P);
  EXPECT_LT(budget.fly(0.5 * P, out, false), 0);
}
