#include "satlayout/thermal/thermal_model.hpp"

#include "satlayout/core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "thermal_test_spec.hpp"

using namespace satlayout;
using namespace satlayout::thermal;
using namespace satlayout::thermal::testing;

namespace {

constexpr double kSigma = 5.670374419e-8;

std::string issues_of(const ThermalSpec& s) {
  try {
    validate(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// Hot: the largest dissipation and the end-of-life absorbed Sun, albedo and
// Earth infrared on the panel; cold: the least dissipation in eclipse, the
// Earth's infrared only. Closed forms of two nodes.
TEST(ThermalModel, OnePanelAndOneUnitInTheHotAndTheColdCase) {
  const ThermalSpec s = one_panel_one_unit();
  const BuiltNetwork b = build_network(s);
  ASSERT_EQ(b.network.nodes.size(), 2u);
  const WorstSolarInput sun = worst_solar_input(BodyFace::north, s.solar);
  const double h = 42164.17 / 6378.137, x = std::sqrt(h * h - 1);
  const double f = (std::atan(1 / x) - x / (h * h)) / std::numbers::pi;  // a side face's view of the Earth
  const double ir = 0.8 * 2.0 * f * 237, absorbed = 0.22 * 2.0 * (sun.flux + 0.30 * f * sun.solar_flux) + ir;
  const Eigen::VectorXd hot = case_loads(s, b, s.cases[0]);
  EXPECT_DOUBLE_EQ(hot[b.unit_node[0]], 100);
  EXPECT_NEAR(hot[b.radiator_cells[0][0]], absorbed, 1e-12);
  const NetworkSolution hs = solve_network(b.network, hot);
  const double panel = std::pow((100 + absorbed) / (kSigma * 0.8 * 2.0), 0.25);
  EXPECT_NEAR(hs.temperature[b.radiator_cells[0][0]], panel, 1e-10 * panel);
  EXPECT_NEAR(hs.temperature[b.unit_node[0]], panel + 100 / 5.0, 1e-10 * panel);
  const Eigen::VectorXd cold = case_loads(s, b, s.cases[1]);
  EXPECT_DOUBLE_EQ(cold[b.unit_node[0]], 20);
  EXPECT_NEAR(cold[b.radiator_cells[0][0]], ir, 1e-12);
  const NetworkSolution c = solve_network(b.network, cold);
  EXPECT_NEAR(c.temperature[b.radiator_cells[0][0]], std::pow((20 + ir) / (kSigma * 1.6), 0.25), 1e-9);
  // A named mode.
  EXPECT_DOUBLE_EQ(unit_dissipation(s.units[0], {DissipationChoice::Rule::mode, "safe"}), 20);
  EXPECT_DOUBLE_EQ(unit_dissipation(s.units[0], {DissipationChoice::Rule::mode, "launch"}), 0);
}

// Unit -> plate -> (radiation) cavity -> (radiation) radiator -> space: each
// step's closed form T_next⁴ + Q/(σ εA) (conduction: T + Q/G).
TEST(ThermalModel, PlateHeatReachesTheRadiatorThroughTheCavity) {
  ThermalSpec s;
  s.space_temperature = 0;
  s.solar.earth_infrared = 0;  // the network's closed form alone
  Radiator r = heat_pipe_panel("south", BodyFace::south, 2.5);
  r.inner_emissivity = 0.85;
  s.radiators.push_back(r);
  s.plates.push_back({"floor1", 3.0, 0.7});
  s.units.push_back(unit_on("OBC", "floor1", 40, 10, 2));
  s.cases = {{"cold", {DissipationChoice::Rule::max, {}}, Life::bol, SunCase::none}};
  const BuiltNetwork b = build_network(s);
  ASSERT_EQ(b.network.nodes.size(), 4u);  // cavity, radiator, plate, unit
  const NetworkSolution sol = solve_network(b.network, case_loads(s, b, s.cases[0]));
  const double tr = std::pow(40 / (kSigma * 0.8 * 2.5), 0.25);
  const double tc = std::pow(40 / (kSigma * 0.85 * r.size.prod()) + std::pow(tr, 4), 0.25);
  const double tp = std::pow(40 / (kSigma * 2 * 0.7 * 3.0) + std::pow(tc, 4), 0.25);
  EXPECT_NEAR(sol.temperature[b.radiator_cells[0][0]], tr, 1e-9 * tr);
  EXPECT_NEAR(sol.temperature[b.cavity_node], tc, 1e-9 * tc);
  EXPECT_NEAR(sol.temperature[b.plate_node[0]], tp, 1e-9 * tp);
  EXPECT_NEAR(sol.temperature[b.unit_node[0]], tp + 40 / 2.0, 1e-9 * tp);
}

// A panel without heat pipes in cells: a unit across the middle of two
// cells shares its conductance equally and the cells stay equal; off to
// one side, the cell under it is the hotter. Energy balances either way.
TEST(ThermalModel, AUnitOnAPanelOfCellsConductsToTheCellsUnderItsFootprint) {
  ThermalSpec s = one_panel_one_unit();
  s.solar.earth_infrared = 0;  // the network's closed form alone
  Radiator& r = s.radiators[0];
  r.spreading = Spreading::none;
  r.cells = {2, 1};
  r.in_plane_conductance = 0.3;
  ThermalUnit& u = s.units[0];
  u.footprint = FluxSource{{0.0, 0.0}, {0.4, 0.3}, 0, 0};
  BuiltNetwork b = build_network(s);
  ASSERT_EQ(b.radiator_cells[0].size(), 2u);
  NetworkSolution sol = solve_network(b.network, case_loads(s, b, s.cases[1]));
  const double t0 = sol.temperature[b.radiator_cells[0][0]], t1 = sol.temperature[b.radiator_cells[0][1]];
  EXPECT_NEAR(t0, t1, 1e-9);
  EXPECT_NEAR(t0, std::pow(20 / (kSigma * 1.6), 0.25), 1e-9);
  u.footprint->center = {-0.4, 0.0};  // wholly on cell 0
  b = build_network(s);
  sol = solve_network(b.network, case_loads(s, b, s.cases[1]));
  EXPECT_GT(sol.temperature[b.radiator_cells[0][0]], sol.temperature[b.radiator_cells[0][1]] + 1);
  EXPECT_NEAR(sol.total_to_space, 20, 1e-9 * 20);
}

TEST(ThermalModel, ValidateListsEveryBrokenRule) {
  EXPECT_EQ(issues_of(one_panel_one_unit()), "");
  ThermalSpec s = one_panel_one_unit();
  s.units.push_back(unit_on("north", "nowhere", 1, 1));
  s.units.back().thermal.operating = {300, 290};
  s.units.back().thermal.dissipation.push_back({"nominal", -3});
  s.joints.push_back({"north", "floor9", 1});
  s.cases.push_back({"hot", {DissipationChoice::Rule::mode, "launch"}, Life::eol, SunCase::worst});
  s.radiators[0].spreading = Spreading::none;
  s.radiators[0].cells = {2, 2};
  s.radiators[0].in_plane_conductance = 0.2;
  const std::string msg = issues_of(s);
  for (const char* part : {"units[1].name = north: is already the name of another radiator",
                           "units[1].mount = nowhere: must name a radiator or a plate",
                           "units[1].dissipation.nominal: duplicate mode",
                           "units[1].dissipation.nominal = -3: must not be negative (W)",
                           "units[1].operating_temperature.max = 290: must exceed the minimum (300 K)",
                           "joints[0].between = floor9: must name a radiator or a plate",
                           "cases[2].name = hot: duplicate case name",
                           "cases[2].dissipation = launch: must be a mode some unit's dissipation lists",
                           "units[0].position: a unit on north (more than one cell) needs its position and footprint"})
    EXPECT_NE(msg.find(part), std::string::npos) << part << "\n" << msg;
}
