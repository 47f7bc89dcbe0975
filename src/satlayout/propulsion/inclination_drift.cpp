#include "satlayout/propulsion/inclination_drift.hpp"

#include "satlayout/propulsion/geo_orbit.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace satlayout::propulsion {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kObliquity = 23.439291 * kDeg;      // J2000
constexpr double kMoonInclination = 5.145 * kDeg;    // to the ecliptic
constexpr double kSunMu = 1.32712440018e20;          // [m^3/s^2]
constexpr double kAu = 1.495978707e11;               // [m]
constexpr double kEarthEccentricity = 0.0167086;
constexpr double kMoonMu = 4.9028000661e12;          // [m^3/s^2]
constexpr double kMoonDistance = 384'399'000.0;      // [m] semi-major axis
constexpr double kMoonEccentricity = 0.0549;

// μ / <r³> of a body on an ellipse: the ring's tidal strength. [1/s²]
double tidal(double mu, double a, double e) { return mu / (a * a * a * std::pow(1 - e * e, 1.5)); }

// The equatorial components of the Moon's orbit normal.
Eigen::Vector3d moon_normal(double decimal_year) {
  const double node = moon_node_longitude(decimal_year);
  const double x = std::sin(kMoonInclination) * std::sin(node);
  const double y = -std::sin(kMoonInclination) * std::cos(node);
  const double z = std::cos(kMoonInclination);
  return {x, y * std::cos(kObliquity) - z * std::sin(kObliquity), y * std::sin(kObliquity) + z * std::cos(kObliquity)};
}

Eigen::Vector2d ring_rate(const Eigen::Vector3d& k, double tidal_strength) {
  const double scale = -0.75 * tidal_strength / geo_mean_motion() * k.z();
  return {scale * k.x(), scale * k.y()};
}

}  // namespace

double moon_node_longitude(double decimal_year) {
  const double centuries = (decimal_year - 2000.0) / 100.0;
  return (125.04452 - 1934.136261 * centuries) * kDeg;
}

double moon_orbit_inclination(double decimal_year) { return std::acos(moon_normal(decimal_year).z()); }

Eigen::Vector2d luni_solar_inclination_rate(double decimal_year) {
  const Eigen::Vector3d sun_normal(0, -std::sin(kObliquity), std::cos(kObliquity));  // the ecliptic pole
  return ring_rate(sun_normal, tidal(kSunMu, kAu, kEarthEccentricity)) +
         ring_rate(moon_normal(decimal_year), tidal(kMoonMu, kMoonDistance, kMoonEccentricity));
}

double inclination_drift_rate(const InclinationDrift& drift, double t) {
  if (drift.model == InclinationDriftModel::constant) return drift.rate;
  return luni_solar_inclination_rate(drift.epoch_year + t / kJulianYear).norm();
}

double inclination_drift(const InclinationDrift& drift, double t0, double t1) {
  return inclination_drift_rate(drift, 0.5 * (t0 + t1)) * (t1 - t0);
}

double max_inclination_drift_rate(const InclinationDrift& drift, double t_end) {
  double best = inclination_drift_rate(drift, t_end);
  for (double t = 0; t < t_end; t += 30 * kDay) best = std::max(best, inclination_drift_rate(drift, t));
  return best;
}

}  // namespace satlayout::propulsion
