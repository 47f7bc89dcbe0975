#include "satlayout/thermal/radiator.hpp"

#include "satlayout/core/error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace satlayout;
using namespace satlayout::thermal;

namespace {

Radiator panel() {
  Radiator r;
  r.name = "north";
  r.face = BodyFace::north;
  r.size = {2.0, 1.5};
  r.area = 2.8;
  r.surface = {0.80, 0.08, 0.22};
  r.max_temperature = 318.15;  // 45 degC
  r.spreading_radius = 0.1;
  return r;
}

std::string issues_of(const Radiator& r) {
  try {
    validate(r, "radiators[0]");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// A flat panel with no view to other surfaces: Q = ε σ A T⁴ − α A q_solar.
TEST(Radiator, CapacityIsEmissionAtTheMaximumTemperatureLessTheAbsorbedSun) {
  const Radiator r = panel();
  const double sigma = 5.670374419e-8;
  const RadiatorCapacity c = radiator_capacity(r, 500, Life::eol);
  const double emitted = 0.80 * sigma * 2.8 * std::pow(318.15, 4);  // 1301.3 W
  EXPECT_NEAR(c.emitted, emitted, 1e-9 * emitted);
  EXPECT_NEAR(c.absorbed, 0.22 * 2.8 * 500, 1e-12);
  EXPECT_NEAR(c.capacity, emitted - 308.0, 1e-9 * emitted);
  EXPECT_NEAR(c.areal, (emitted - 308.0) / 2.8, 1e-9 * emitted);
  EXPECT_NEAR(radiator_capacity(r, 500, Life::bol).absorbed, 0.08 * 2.8 * 500, 1e-12);
  EXPECT_NEAR(c.emitted, 1301.3, 0.1);  // the same by hand: 4.536e-8 x 2.8 x 1.0245e10
  EXPECT_EQ(c.absorbed_earth, 0);  // no external loads given: the flat panel alone
  // In the worst case of its face, at the end of life, with the Earth's
  // infrared (ε), its albedo that day (α) and a 3 K sink.
  const SolarEnvironment env;
  const RadiatorCapacity w = worst_case_capacity(r, env, 3);
  const WorstSolarInput sun = worst_solar_input(BodyFace::north, env);
  EXPECT_DOUBLE_EQ(w.solar_flux, sun.flux);
  const double f = earth_view_factor(BodyFace::north, env);
  const double earth = 0.80 * 2.8 * f * 237 + 0.22 * 2.8 * f * 0.30 * sun.solar_flux;
  EXPECT_NEAR(w.absorbed_earth, earth, 1e-12);
  EXPECT_NEAR(w.emitted, 0.80 * sigma * 2.8 * (std::pow(318.15, 4) - 81), 1e-9 * emitted);
  EXPECT_NEAR(w.capacity, w.emitted - 0.22 * 2.8 * w.solar_flux - earth, 1e-9 * emitted);
  EXPECT_LT(earth, 1e-3 * w.capacity);  // a side panel hardly sees the Earth
  // A cold panel under a strong Sun rejects nothing: negative, as computed.
  Radiator cold = r;
  cold.max_temperature = 200;
  EXPECT_LT(radiator_capacity(cold, 1400, Life::eol).capacity, 0);
}

// The view factors to the Earth's disc against a direct integration of
// cos θ / π over the directions within the Earth's angular radius of nadir.
TEST(Radiator, TheEarthViewFactorsMatchAnIntegrationOverTheDisc) {
  const SolarEnvironment env;
  const double rho = env.earth_angular_radius();
  const int n = 400;
  double side = 0, deck = 0;  // normal perpendicular to nadir; normal on nadir
  for (int i = 0; i < n; ++i) {
    const double t = (i + 0.5) * rho / n;
    for (int j = 0; j < 2 * n; ++j) {
      const double p = (j + 0.5) * std::numbers::pi / n;
      const double w = std::sin(t) * (rho / n) * (std::numbers::pi / n) / std::numbers::pi;
      side += std::max(0.0, std::sin(t) * std::cos(p)) * w;
      deck += std::cos(t) * w;
    }
  }
  for (const BodyFace f : {BodyFace::north, BodyFace::south, BodyFace::east, BodyFace::west})
    EXPECT_NEAR(earth_view_factor(f, env), side, 1e-5 * side);  // the midpoint rule to O(1/n²)
  EXPECT_NEAR(earth_view_factor(BodyFace::earth, env), deck, 1e-5 * deck);
  EXPECT_NEAR(side, 7.396e-4, 1e-7);
  EXPECT_NEAR(deck, 0.02288, 1e-5);
  EXPECT_EQ(earth_view_factor(BodyFace::anti_earth, env), 0);
  const ExternalLoads e = earth_loads(BodyFace::earth, env, 1400, 3);
  EXPECT_NEAR(e.earth_infrared, deck * 237, 1e-6);
  EXPECT_NEAR(e.albedo, deck * 0.30 * 1400, 1e-6);
  EXPECT_EQ(e.sink_temperature, 3);
}

// Without heat pipes the limit defaults to the areal capacity; with them
// only a given limit applies.
TEST(Radiator, TheFluxLimitDefaultsToTheArealCapacityAndTheFinLengthIsItsFormula) {
  Radiator r = panel();
  const RadiatorCapacity c = radiator_capacity(r, 500, Life::eol);
  EXPECT_FALSE(flux_density_limit(r, c).has_value());
  r.max_flux_density = 2500;
  EXPECT_EQ(flux_density_limit(r, c), 2500);
  r.spreading = Spreading::none;
  EXPECT_EQ(flux_density_limit(r, c), 2500);
  r.max_flux_density.reset();
  EXPECT_EQ(flux_density_limit(r, c), c.areal);
  // k t = 0.17 W/K (two 0.5 mm aluminium sheets), ε 0.8 at 313 K: about 0.175 m.
  const double l = fin_length(0.17, 0.8, 313);
  EXPECT_NEAR(l, std::sqrt(0.17 / (4 * 0.8 * 5.670374419e-8 * std::pow(313, 3))), 1e-15);
  EXPECT_NEAR(l, 0.175, 0.001);
}

TEST(Radiator, ValidateListsEveryBrokenRule) {
  EXPECT_EQ(issues_of(panel()), "");
  Radiator r = panel();
  r.area = 3.5;  // more than 2 x 1.5
  r.surface.emissivity = 1.2;
  r.cells = {2, 2};  // heat pipes are one node; and no in-plane conductance
  r.max_temperature = 0;
  const std::string msg = issues_of(r);
  for (const char* part : {"radiators[0].area = 3.5: must not exceed the panel's rectangle (3 m^2)",
                           "radiators[0].surface.emissivity = 1.2: must lie in [0, 1]",
                           "radiators[0].cells = [2, 2]: a panel with heat pipes is one isothermal node",
                           "radiators[0].in_plane_conductance = 0: must be positive",
                           "radiators[0].max_temperature = 0: must be positive (K)"})
    EXPECT_NE(msg.find(part), std::string::npos) << part << "\n" << msg;
  r = panel();
  r.spreading = Spreading::none;
  r.cells = {3, 2};
  r.in_plane_conductance = 0.2;
  EXPECT_EQ(issues_of(r), "");
}
