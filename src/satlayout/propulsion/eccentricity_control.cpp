#include "satlayout/propulsion/eccentricity_control.hpp"

#include "satlayout/propulsion/geo_orbit.hpp"

#include <algorithm>
#include <numbers>

namespace satlayout::propulsion {
namespace {
double sun_rate() { return 2 * std::numbers::pi / kSiderealYear; }
}  // namespace

double solar_pressure_acceleration(double area, double coefficient, double mass) {
  return kSolarPressure * coefficient * area / mass;
}

double natural_eccentricity_radius(double acceleration) { return 1.5 * acceleration / (geo_speed() * sun_rate()); }

double eccentricity_control_delta_v_rate(double acceleration, double e_max) {
  return std::max(0.75 * acceleration - 0.5 * geo_speed() * e_max * sun_rate(), 0.0);
}

}  // namespace satlayout::propulsion
