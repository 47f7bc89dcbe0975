#include "satlayout/thermal/thermal_check.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "thermal_test_spec.hpp"

using namespace satlayout::thermal;
using namespace satlayout::thermal::testing;

namespace {

// North and south radiators, a floor joined to both, units on each and on the floor.
ThermalSpec two_panels() {
  ThermalSpec s;
  s.radiators.push_back(heat_pipe_panel("north", BodyFace::north, 2.0));
  s.radiators.push_back(heat_pipe_panel("south", BodyFace::south, 3.0));
  s.plates.push_back({"floor1", 2.5, 0.85});
  s.joints.push_back({"floor1", "north", 1.5});
  s.joints.push_back({"floor1", "south", 1.5});
  s.units.push_back(unit_on("TWTA1", "north", 150, 10));
  s.units.back().footprint = FluxSource{{-0.2, 0}, {0.3, 0.2}, 0, 0};
  s.units.push_back(unit_on("TWTA2", "north", 150, 10));
  s.units.back().footprint = FluxSource{{0.2, 0}, {0.3, 0.2}, 0, 0};
  s.units.push_back(unit_on("PCU", "south", 80, 40));
  s.units.push_back(unit_on("OBC", "floor1", 50, 30, 1.0));
  s.units.back().thermal.emissivity = 0.85;
  s.units.back().thermal.radiating_area = 0.3;
  return s;
}

}  // namespace

TEST(ThermalCheck, EveryCaseBalancesAndEveryUnitIsComparedWithItsLimits) {
  const ThermalSpec s = two_panels();
  const ThermalCheck c = check_thermal(s);
  ASSERT_EQ(c.cases.size(), 2u);
  for (const auto& r : c.cases) {
    EXPECT_LT(r.balance_error, 1e-9) << r.load_case.name;
    EXPECT_NEAR(r.solution.total_load, r.dissipation + r.absorbed_external, 1e-9 * r.solution.total_load);
    ASSERT_EQ(r.units.size(), 4u);
    for (const auto& u : r.units) {
      EXPECT_DOUBLE_EQ(u.margin_hot, u.operating.max - u.temperature);
      EXPECT_DOUBLE_EQ(u.margin_cold, u.temperature - u.operating.min);
    }
    double from_bus = 0;
    for (const auto& p : r.radiators) from_bus += p.from_bus;
    EXPECT_NEAR(from_bus, r.dissipation, 1e-6 * r.dissipation);  // what the units dissipate, the panels reject
  }
  EXPECT_DOUBLE_EQ(c.cases[0].dissipation, 150 + 150 + 80 + 50);
  EXPECT_DOUBLE_EQ(c.cases[1].dissipation, 10 + 10 + 40 + 30);
  EXPECT_GT(c.cases[0].absorbed_external, 0);
  // In eclipse only the Earth's infrared: ε A F q_IR on both side panels (5 m² at ε 0.8).
  EXPECT_NEAR(c.cases[1].absorbed_external, 0.8 * 5.0 * earth_view_factor(BodyFace::north, s.solar) * 237, 1e-12);
  // The hot case is hotter for every unit.
  for (std::size_t i = 0; i < 4; ++i) EXPECT_GT(c.cases[0].units[i].temperature, c.cases[1].units[i].temperature + 5);
}

// The direct load of a radiator: its units' largest dissipation plus a share
// of the floor's by radiating area; the flux is the exact smeared maximum.
TEST(ThermalCheck, RadiatorLoadsShareTheFloorByAreaAndTheFluxIsTheExactMaximum) {
  const ThermalSpec s = two_panels();
  const auto r = radiator_checks(s);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r[0].mounted, 300);
  EXPECT_NEAR(r[0].cavity_share, 50 * 2.0 / 5.0, 1e-12);
  EXPECT_NEAR(r[1].cavity_share, 50 * 3.0 / 5.0, 1e-12);
  EXPECT_NEAR(r[1].load, 80 + 30, 1e-12);
  EXPECT_NEAR(r[0].margin, worst_case_capacity(s.radiators[0], s.solar, s.space_temperature).capacity - 320, 1e-9);
  std::vector<FluxSource> sources{*s.units[0].footprint, *s.units[1].footprint};
  sources[0].power = sources[1].power = 150;
  EXPECT_NEAR(r[0].flux.density, max_flux_density(FluxPanel{s.radiators[0].size, 0.1}, sources).density, 1e-9);
  EXPECT_NEAR(r[0].flux.density, 2 * 150 / (0.5 * 0.4), 1e-9);  // the two spreads overlap between the units
  EXPECT_DOUBLE_EQ(r[1].flux.density, 0);  // no footprint given on south
  EXPECT_FALSE(r[0].flux_limit.has_value());  // heat pipes and no limit given
  // North carries 320 W, south 110 W: imbalance 210 / 430.
  const NorthSouthBalance b = north_south_balance(s, r);
  EXPECT_NEAR(b.north, 320, 1e-12);
  EXPECT_NEAR(b.south, 110, 1e-12);
  EXPECT_NEAR(b.imbalance(), 210.0 / 430.0, 1e-12);
  EXPECT_NEAR(check_thermal(s).north_south.imbalance(), b.imbalance(), 1e-15);
  EXPECT_EQ(NorthSouthBalance{}.imbalance(), 0);
}

// The smeared flux against a given limit (1500 W/m^2 between the two TWTAs)
// and against the areal capacity of a panel without heat pipes.
TEST(ThermalCheck, TheFluxLimitIsChecked) {
  ThermalSpec s = two_panels();
  s.radiators[0].max_flux_density = 2000;
  EXPECT_TRUE(radiator_checks(s)[0].within());
  s.radiators[0].max_flux_density = 1000;
  const RadiatorCheck over = radiator_checks(s)[0];
  EXPECT_FALSE(over.within());
  EXPECT_GT(over.margin, 0);  // within capacity: the flux alone fails
  EXPECT_EQ(over.flux.sources, (std::vector<int>{0, 1}));
  s.radiators[0].max_flux_density.reset();
  s.radiators[0].spreading = Spreading::none;
  const RadiatorCheck local = radiator_checks(s)[0];
  EXPECT_EQ(local.flux_limit, local.capacity.areal);
  EXPECT_FALSE(local.within());
}

// A radiator loaded beyond its capacity by construction: its margin is the
// overload, the network puts it above its maximum temperature, and the
// check fails naming it.
TEST(ThermalCheck, AnOverloadedRadiatorFailsTheCheck) {
  ThermalSpec s = two_panels();
  EXPECT_TRUE(check_thermal(s).radiators[0].within()) << check_thermal(s).radiators[0].margin;
  s.units[0].thermal.dissipation[0].second = 900;  // north: 1050 W on 2 m^2
  const ThermalCheck c = check_thermal(s);
  EXPECT_FALSE(c.within());
  const RadiatorCheck& north = c.radiators[0];
  EXPECT_EQ(north.name, "north");
  EXPECT_NEAR(north.margin, north.capacity.capacity - (900 + 150 + 20), 1e-9);
  EXPECT_LT(north.margin, -300);
  EXPECT_FALSE(north.within());
  EXPECT_GT(c.cases[0].radiators[0].temperature, c.cases[0].radiators[0].max_temperature);
  EXPECT_FALSE(c.cases[0].radiators[0].within());
  EXPECT_LT(c.cases[0].units[0].margin_hot, 0);  // and TWTA1 is far above its limit
}
