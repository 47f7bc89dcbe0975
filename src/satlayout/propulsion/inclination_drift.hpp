#pragma once
// Long-term drift of the inclination of a geostationary orbit (SPEC §5.1,
// docs/propulsion.md "North-south"). Either a constant rate, or the
// luni-solar model: the Sun and the Moon, each averaged over its own orbit
// (a ring) and over the satellite's, pull the orbit plane of a
// near-equatorial satellite; the Moon's ring is inclined to the equator by
// 18.3 to 28.6 deg as its node regresses once in 18.6 years, so the rate
// swings between about 0.75 and 0.95 deg/yr. Earth's J2 (which only turns the
// small inclination vector between two manoeuvres) and the month- and
// year-periodic terms are left out.

#include <Eigen/Dense>

namespace satlayout::propulsion {

enum class InclinationDriftModel { constant, luni_solar };

struct InclinationDrift {
  InclinationDriftModel model = InclinationDriftModel::luni_solar;
  double rate = 0;             //!< [rad/s] the constant model's rate
  double epoch_year = 2030.0;  //!< decimal year at mission time 0 (luni-solar: the Moon's node)
};

// Longitude of the Moon's ascending node on the ecliptic [rad] at a decimal
// year (mean node: 125.04452 deg - 1934.136261 deg per Julian century from J2000).
double moon_node_longitude(double decimal_year);
// Inclination of the Moon's orbit to the equator [rad] at a decimal year.
double moon_orbit_inclination(double decimal_year);

// The luni-solar rate of the inclination vector (i cos Ω, i sin Ω) in the
// equatorial frame (x toward the vernal equinox) at a decimal year [rad/s]:
// sum over Sun and Moon of -(3/4) (μ_b / (a_b³ (1 - e_b²)^(3/2))) / n (k_b . z) (k_b,x, k_b,y),
// k_b the unit normal of the body's orbit, n the satellite's mean motion.
Eigen::Vector2d luni_solar_inclination_rate(double decimal_year);

// Magnitude of the drift rate at mission time t [s] (t = 0 at the epoch). [rad/s]
double inclination_drift_rate(const InclinationDrift& drift, double t);
// Inclination accumulated between mission times t0 and t1 [s], the rate taken
// at the interval's middle (it turns by 0.06 deg and changes by < 0.1 % in a month). [rad]
double inclination_drift(const InclinationDrift& drift, double t0, double t1);
// Largest rate over mission times [0, t_end] (sampled every 30 days and at the ends). [rad/s]
double max_inclination_drift_rate(const InclinationDrift& drift, double t_end);

}  // namespace satlayout::propulsion
