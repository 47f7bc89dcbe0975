#pragma once
// The geostationary orbit and the ΔV of its manoeuvres (SPEC §5.1,
// docs/propulsion.md). Circular equatorial orbit of radius r; every ΔV here
// is impulsive.

namespace satlayout::propulsion {

inline constexpr double kEarthMu = 3.986004418e14;         //!< [m^3/s^2]
inline constexpr double kGeoRadius = 42'164'170.0;         //!< [m] SPEC §5.1
inline constexpr double kEarthRadius = 6'378'137.0;        //!< [m] equatorial (the reference radius of EGM2008)
inline constexpr double kStandardGravity = 9.80665;        //!< [m/s^2] g0, Isp [s] * g0 = c [m/s]
inline constexpr double kDay = 86'400.0;                   //!< [s]
inline constexpr double kJulianYear = 365.25 * kDay;       //!< [s] the unit `yr` of input files
inline constexpr double kSiderealYear = 365.256363004 * kDay;  //!< [s] the Sun's period in inertial space
inline constexpr double kSolarPressure = 4.56e-6;          //!< [N/m^2] at 1 au, absorbed (SPEC §2.7)

double geo_speed();        //!< [m/s] v = sqrt(μ/r) ≈ 3074.7
double geo_mean_motion();  //!< [rad/s] n = sqrt(μ/r³)

// ΔV that turns the orbit plane by delta_i [rad]: 2 v sin(Δi/2) (≈ v Δi). [m/s]
double plane_change_delta_v(double delta_i);
// ΔV that raises a circular orbit by delta_a [m] with two tangential burns
// (Hohmann, to first order in Δa/r): v Δa / (2 r). [m/s]
double orbit_raise_delta_v(double delta_a);

}  // namespace satlayout::propulsion
