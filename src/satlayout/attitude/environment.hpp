#pragma once
// The GEO environment of the closed-loop check (SPEC §2.7) and the
// disturbance torques it produces.
//
// Inertial frame N = the orbit frame at t = 0: +Z_N toward nadir, +X_N along
// the velocity, +Y_N = −orbit normal (south). With the identity attitude the
// body is in its normal GEO attitude (Earth deck +Z toward nadir, arrays on
// ±Y). The nadir turns about the orbit normal at the orbital rate
// n = sqrt(μ/r³) (once a sidereal day); the Sun turns in N once a year, so in
// the orbit frame once a solar day.

#include "satlayout/thrusters/thruster_config.hpp"

#include <Eigen/Dense>

#include <vector>

namespace satlayout::attitude {

inline constexpr double kEarthMu = 3.986004418e14;       //!< [m^3/s^2]
inline constexpr double kGeoRadius = 42'164'000.0;      //!< [m] SPEC §2.7
inline constexpr double kSolarPressure = 4.56e-6;       //!< [N/m^2] at 1 au, SPEC §2.7
inline constexpr double kTropicalYear = 365.24219 * 86400.0;  //!< [s]

double geo_orbit_rate();  //!< [rad/s] sqrt(μ/r³)

struct SunGeometry {
  double declination = 0;    //!< [rad] Sun above (+) the orbit plane toward north; ±23.44° at the solstices
  double initial_angle = 0;  //!< [rad] Sun's angle in the orbit plane from −Z_N (local noon at t = 0) toward +X_N
};

Eigen::Vector3d nadir_N(double t);                           //!< unit, at time t [s]
Eigen::Vector3d sun_N(const SunGeometry& sun, double t);    //!< unit, from the spacecraft to the Sun

// 3 n² ô × I ô with ô the nadir in body axes [N*m].
Eigen::Vector3d gravity_gradient_torque(const Eigen::Matrix3d& inertia_C, const Eigen::Vector3d& nadir_B);

// A flat plate lit by the Sun: area, unit normal, centre of pressure (its centre).
struct SolarPlate {
  double area = 0;                                          //!< [m^2]
  Eigen::Vector3d normal_B = Eigen::Vector3d::UnitX();      //!< unit
  Eigen::Vector3d center_B = Eigen::Vector3d::Zero();       //!< [m]
};
// The configuration's appendages as plates (area 4 |u × v| of the half edges).
std::vector<SolarPlate> solar_plates(const thrusters::ThrusterConfig& config);

// Solar-radiation-pressure torque about com_B: each plate (lit on whichever
// face sees the Sun, no shadowing) takes F = −P A cosθ [(1 − ρ) ŝ + 2 ρ cosθ n̂]
// at its centre; ρ = specular reflectivity. [N*m]
Eigen::Vector3d solar_pressure_torque(const std::vector<SolarPlate>& plates, const Eigen::Vector3d& com_B,
                                      const Eigen::Vector3d& sun_B, double reflectivity);

}  // namespace satlayout::attitude
