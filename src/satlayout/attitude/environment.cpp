#include "satlayout/attitude/environment.hpp"

#include <cmath>
#include <numbers>

namespace satlayout::attitude {

double geo_orbit_rate() { return std::sqrt(kEarthMu / (kGeoRadius * kGeoRadius * kGeoRadius)); }

Eigen::Vector3d nadir_N(double t) {
  const double a = geo_orbit_rate() * t;
  return {-std::sin(a), 0, std::cos(a)};
}

Eigen::Vector3d sun_N(const SunGeometry& sun, double t) {
  const double lambda = sun.initial_angle + 2 * std::numbers::pi * t / kTropicalYear;
  const double c = std::cos(sun.declination);
  return {c * std::sin(lambda), -std::sin(sun.declination), -c * std::cos(lambda)};
}

Eigen::Vector3d gravity_gradient_torque(const Eigen::Matrix3d& inertia_C, const Eigen::Vector3d& nadir_B) {
  const double n = geo_orbit_rate();
  return 3 * n * n * nadir_B.cross(inertia_C * nadir_B);
}

std::vector<SolarPlate> solar_plates(const thrusters::ThrusterConfig& config) {
  std::vector<SolarPlate> plates;
  for (const auto& a : config.appendages) {
    const Eigen::Vector3d n = a.half_edge_u_B.cross(a.half_edge_v_B);
    plates.push_back({4 * n.norm(), n.normalized(), a.center_B});
  }
  return plates;
}

Eigen::Vector3d solar_pressure_torque(const std::vector<SolarPlate>& plates, const Eigen::Vector3d& com_B,
                                      const Eigen::Vector3d& sun_B, double reflectivity) {
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  for (const auto& p : plates) {
    double c = p.normal_B.dot(sun_B);
    const Eigen::Vector3d n = c < 0 ? Eigen::Vector3d(-p.normal_B) : p.normal_B;  // the lit face's normal
    c = std::abs(c);
    const Eigen::Vector3d force = -kSolarPressure * p.area * c * ((1 - reflectivity) * sun_B + 2 * reflectivity * c * n);
    torque += (p.center_B - com_B).cross(force);
  }
  return torque;
}

}  // namespace satlayout::attitude
