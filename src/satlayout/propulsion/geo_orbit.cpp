#include "satlayout/propulsion/geo_orbit.hpp"

#include <cmath>

namespace satlayout::propulsion {

double geo_speed() { return std::sqrt(kEarthMu / kGeoRadius); }

double geo_mean_motion() { return std::sqrt(kEarthMu / (kGeoRadius * kGeoRadius * kGeoRadius)); }

double plane_change_delta_v(double delta_i) { return 2 * geo_speed() * std::sin(0.5 * delta_i); }

double orbit_raise_delta_v(double delta_a) { return geo_speed() * delta_a / (2 * kGeoRadius); }

}  // namespace satlayout::propulsion
