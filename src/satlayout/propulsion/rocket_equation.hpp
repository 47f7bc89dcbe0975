#pragma once
// Tsiolkovsky's rocket equation with an effective exhaust velocity c_eff
// [m/s]: the ΔV along the burn direction per kilogram of propellant burnt,
// i.e. c times the burn's efficiency η (SPEC §5.1, §5.2).

namespace satlayout::propulsion {

// Propellant burnt by a burn of delta_v [m/s] starting at mass m0 [kg]:
// m0 (1 - exp(-ΔV / c_eff)). [kg]
double rocket_propellant(double m0, double delta_v, double exhaust_velocity);
// ΔV of burning m0 - m1 [kg]: c_eff ln(m0 / m1). [m/s]
double rocket_delta_v(double m0, double m1, double exhaust_velocity);

}  // namespace satlayout::propulsion
