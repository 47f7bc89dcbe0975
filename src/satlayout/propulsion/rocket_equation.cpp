#include "satlayout/propulsion/rocket_equation.hpp"

#include <cmath>

namespace satlayout::propulsion {

// expm1 keeps the small burns of station keeping accurate (ΔV / c ~ 1e-3).
double rocket_propellant(double m0, double delta_v, double exhaust_velocity) {
  return -m0 * std::expm1(-delta_v / exhaust_velocity);
}

double rocket_delta_v(double m0, double m1, double exhaust_velocity) { return exhaust_velocity * std::log(m0 / m1); }

}  // namespace satlayout::propulsion
