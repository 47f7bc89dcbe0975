#pragma once
// Eccentricity driven by solar radiation pressure and its control (SPEC
// §5.1, docs/propulsion.md "Eccentricity"). A constant force f per unit mass
// in the orbit plane turns the eccentricity vector at |de/dt| = 3 f / (2 v),
// perpendicular to the force; as the Sun goes round once a year the vector
// describes a circle of radius 3 f / (2 v n_s). The sun-pointing-perigee
// strategy keeps it on a circle of radius e_max that turns with the Sun; the
// difference, (3 f / (2 v) - e_max n_s) per second, is corrected by
// tangential burns at ΔV = (v / 2) Δe.

namespace satlayout::propulsion {

// f = P C_R A / m: pressure at 1 au times the coefficient C_R (1 absorbed,
// 2 specular), area facing the Sun [m²], mass [kg]. [m/s²]
double solar_pressure_acceleration(double area, double coefficient, double mass);
// The uncontrolled circle's radius 3 f / (2 v n_s), n_s = 2π / sidereal year.
double natural_eccentricity_radius(double acceleration);
// ΔV per second of the control that keeps |e| at e_max: (3 f / 4 - v e_max n_s / 2), 0 when
// the natural circle is inside e_max. [m/s per s]
double eccentricity_control_delta_v_rate(double acceleration, double e_max);

}  // namespace satlayout::propulsion
