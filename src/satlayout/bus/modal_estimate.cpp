#include "satlayout/bus/modal_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace satlayout::bus {
namespace {

// The beam's own mass as this many equal point masses at segment centres:
// the quotient converges as 1/N², 400 puts the error below 1e-5.
constexpr int kSegments = 400;

std::vector<LumpedMass> all_masses(const BeamModel& beam) {
  if (!(beam.length > 0)) throw std::invalid_argument("beam length must be positive");
  std::vector<LumpedMass> m = beam.masses;
  if (beam.mass_per_length > 0) {
    const double dz = beam.length / kSegments;
    for (int k = 0; k < kSegments; ++k) m.push_back({beam.mass_per_length * dz, (k + 0.5) * dz});
  }
  for (const auto& p : m)
    if (p.mass < 0 || p.z < 0 || p.z > beam.length * (1 + 1e-12))
      throw std::invalid_argument("a lumped mass lies outside the beam or is negative");
  return m;
}

// ω = sqrt(Σ m u / Σ m u²) for the static deflection u under unit-g loads;
// influence(z, a) is the deflection at z of a unit load at a.
template <class Influence>
double rayleigh_hz(const std::vector<LumpedMass>& m, Influence influence) {
  std::vector<double> u(m.size(), 0.0);
  for (std::size_t i = 0; i < m.size(); ++i)
    for (const auto& load : m) u[i] += load.mass * influence(m[i].z, load.z);
  double num = 0, den = 0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    num += m[i].mass * u[i];
    den += m[i].mass * u[i] * u[i];
  }
  if (!(den > 0)) throw std::invalid_argument("the beam carries no mass");
  return std::sqrt(num / den) / (2 * std::numbers::pi);
}

}  // namespace

BeamModel thin_tube_beam(double length, double radius, double thickness, double young_modulus,
                         double mass_per_length) {
  BeamModel b;
  b.length = length;
  b.bending_stiffness = young_modulus * std::numbers::pi * radius * radius * radius * thickness;
  b.axial_stiffness = young_modulus * 2 * std::numbers::pi * radius * thickness;
  b.mass_per_length = mass_per_length;
  return b;
}

double lateral_frequency_hz(const BeamModel& beam) {
  if (!(beam.bending_stiffness > 0)) throw std::invalid_argument("bending stiffness must be positive");
  const double ei = beam.bending_stiffness;
  // Cantilever deflection at z under a unit load at a (Euler-Bernoulli).
  return rayleigh_hz(all_masses(beam), [ei](double z, double a) {
    return z <= a ? z * z * (3 * a - z) / (6 * ei) : a * a * (3 * z - a) / (6 * ei);
  });
}

double axial_frequency_hz(const BeamModel& beam) {
  if (!(beam.axial_stiffness > 0)) throw std::invalid_argument("axial stiffness must be positive");
  const double ea = beam.axial_stiffness;
  return rayleigh_hz(all_masses(beam), [ea](double z, double a) { return std::min(z, a) / ea; });
}

}  // namespace satlayout::bus
