#pragma once
// East-west drift of a geostationary satellite from the Earth's triaxiality
// (SPEC §5.1, docs/propulsion.md "East-west"): the tesseral harmonics of the
// geopotential give a tangential acceleration a_t on the equatorial orbit,
// which changes the semi-major axis and so the longitude drift:
//   λ'' = -3 a_t / r = -3 n² Σ (R/r)^l P_lm(0) m [S_lm cos mλ - C_lm sin mλ],
// over the terms of degree and order 2..4 with P_lm(0) != 0 (22, 31, 33,
// 42, 44; EGM2008 coefficients, unnormalised here). Stable points near 75°E
// and 105°W, unstable near 15°W and 165°E.

namespace satlayout::propulsion {

// Longitude acceleration [rad/s²] (east positive) at the east longitude [rad].
double longitude_acceleration(double longitude);

// ΔV per second of mission [m/s per s] that cancels that drift: a tangential
// ΔV changes the drift rate by -3 ΔV / r, so the yearly ΔV is (r/3) |λ''| yr.
double east_west_delta_v_rate(double longitude);

}  // namespace satlayout::propulsion
