#include "satlayout/propulsion/longitude_drift.hpp"

#include "satlayout/propulsion/geo_orbit.hpp"

#include <array>
#include <cmath>

namespace satlayout::propulsion {
namespace {

// A tesseral term of the geopotential: fully normalised EGM2008 coefficients
// and the unnormalised Legendre function at the equator, P_lm(0).
struct Tesseral {
  int l, m;
  double c_bar, s_bar;
  double p_at_equator;
};

constexpr std::array kTerms{
    Tesseral{2, 2, 2.43914352398e-6, -1.40016683654e-6, 3.0},
    Tesseral{3, 1, 2.03046201047e-6, 2.48200415856e-7, -1.5},
    Tesseral{3, 3, 7.21072657057e-7, 1.41434926192e-6, 15.0},
    Tesseral{4, 2, 3.48079136675e-7, 6.62571345942e-7, -7.5},
    Tesseral{4, 4, -1.88560802735e-7, 3.08853169333e-7, 105.0},
};

double factorial(int k) { return k <= 1 ? 1.0 : k * factorial(k - 1); }

// C_lm = N_lm C̄_lm with N_lm = sqrt(2 (2l + 1) (l - m)! / (l + m)!) for m > 0.
double normalisation(int l, int m) { return std::sqrt(2.0 * (2 * l + 1) * factorial(l - m) / factorial(l + m)); }

}  // namespace

double longitude_acceleration(double longitude) {
  const double n = geo_mean_motion();
  const double ratio = kEarthRadius / kGeoRadius;
  double sum = 0;
  for (const auto& t : kTerms) {
    const double N = normalisation(t.l, t.m);
    sum += std::pow(ratio, t.l) * t.p_at_equator * t.m *
           (N * t.s_bar * std::cos(t.m * longitude) - N * t.c_bar * std::sin(t.m * longitude));
  }
  return -3 * n * n * sum;
}

double east_west_delta_v_rate(double longitude) {
  return kGeoRadius / 3 * std::abs(longitude_acceleration(longitude));
}

}  // namespace satlayout::propulsion
