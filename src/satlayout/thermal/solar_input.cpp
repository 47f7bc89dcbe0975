#include "satlayout/thermal/solar_input.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace satlayout::thermal {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kScanStep = 0.01;       // [day]
constexpr double kYear = 365.25;         // [day] one Julian year from J2000.0

// The component of the Sun's direction along the face's normal, as
// a + b cos(phi) + c sin(phi) over the orbit phase phi (0 at local midnight,
// the satellite behind the Earth): the orbit frame's nadir is cos(phi),
// the velocity sin(phi) (times cos δ), the orbit normal (north) sin δ.
struct Projection {
  double constant = 0, cosine = 0, sine = 0;
};
Projection projection(BodyFace face, double declination) {
  const double s = std::sin(declination), c = std::cos(declination);
  switch (face) {
    case BodyFace::north: return {s, 0, 0};
    case BodyFace::south: return {-s, 0, 0};
    case BodyFace::east: return {0, 0, c};
    case BodyFace::west: return {0, 0, -c};
    case BodyFace::earth: return {0, c, 0};
    case BodyFace::anti_earth: return {0, -c, 0};
  }
  return {};
}

// Half the phase interval around midnight spent in the Earth's shadow: the
// Sun within the Earth's disc, cos δ cos phi > cos ρ.
double eclipse_half_angle(double declination, double earth_angular_radius) {
  const double ratio = std::cos(earth_angular_radius) / std::cos(declination);
  return ratio >= 1 ? 0 : std::acos(ratio);
}

}  // namespace

Eigen::Vector3d outward_normal_B(BodyFace face) {
  switch (face) {
    case BodyFace::north: return -Eigen::Vector3d::UnitY();
    case BodyFace::south: return Eigen::Vector3d::UnitY();
    case BodyFace::east: return Eigen::Vector3d::UnitX();
    case BodyFace::west: return -Eigen::Vector3d::UnitX();
    case BodyFace::earth: return Eigen::Vector3d::UnitZ();
    case BodyFace::anti_earth: return -Eigen::Vector3d::UnitZ();
  }
  return Eigen::Vector3d::Zero();
}

double SolarEnvironment::earth_angular_radius() const { return std::asin(earth_radius / orbit_radius); }

double earth_view_factor(BodyFace face, const SolarEnvironment& env) {
  const double h = env.orbit_radius / env.earth_radius, x = std::sqrt(h * h - 1);
  switch (face) {
    case BodyFace::earth: return 1 / (h * h);  // sin²ρ
    case BodyFace::anti_earth: return 0;
    default: return (std::atan(1 / x) - x / (h * h)) / std::numbers::pi;
  }
}

SunOfDay sun_of_day(double day, const SolarEnvironment& env) {
  const double mean_longitude = (280.460 + 0.9856474 * day) * kDeg;
  const double mean_anomaly = (357.528 + 0.9856003 * day) * kDeg;
  const double ecliptic_longitude =
      mean_longitude + (1.915 * std::sin(mean_anomaly) + 0.020 * std::sin(2 * mean_anomaly)) * kDeg;
  const double distance_au = 1.00014 - 0.01671 * std::cos(mean_anomaly) - 0.00014 * std::cos(2 * mean_anomaly);
  return {std::asin(std::sin(env.obliquity) * std::sin(ecliptic_longitude)),
          env.solar_constant / (distance_au * distance_au)};
}

DailyFaceFlux daily_face_flux(BodyFace face, double declination, double flux, double earth_angular_radius) {
  const Projection p = projection(face, declination);
  const double half_eclipse = eclipse_half_angle(declination, earth_angular_radius);
  const double c = std::cos(declination);
  constexpr double two_pi = 2 * std::numbers::pi;
  switch (face) {
    case BodyFace::north:
    case BodyFace::south: {
      const double lit = std::max(0.0, p.constant) * flux;
      return {lit, lit * (1 - 2 * half_eclipse / two_pi)};
    }
    case BodyFace::east:
    case BodyFace::west:  // lit on half the day, the eclipse's edge-on part removed
      return {flux * c, flux * c * (1 + std::cos(half_eclipse)) / two_pi};
    case BodyFace::earth:  // its midnight peak falls in the eclipse when |δ| < ρ
      return {flux * std::min(c, std::cos(earth_angular_radius)),
              flux * c * (2 - 2 * std::sin(half_eclipse)) / two_pi};
    case BodyFace::anti_earth: return {flux * c, flux * c / std::numbers::pi};
  }
  return {};
}

WorstSolarInput worst_solar_input(BodyFace face, const SolarEnvironment& env) {
  WorstSolarInput worst;
  worst.flux = -1;
  const double rho = env.earth_angular_radius();
  const int steps = static_cast<int>(std::ceil(kYear / kScanStep));
  for (int k = 0; k < steps; ++k) {
    const double day = k * kScanStep;
    const SunOfDay sun = sun_of_day(day, env);
    const DailyFaceFlux f = daily_face_flux(face, sun.declination, sun.flux, rho);
    const double value = env.model == SolarInputModel::peak ? f.peak : f.average;
    if (value > worst.flux) worst = {value, day, sun.declination, sun.flux};
  }
  return worst;
}

}  // namespace satlayout::thermal
