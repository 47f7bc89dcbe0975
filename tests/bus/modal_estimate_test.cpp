// The modal estimate against textbook cantilevers: a tip mass on a uniform
// beam (bending: Euler-Bernoulli frequency equation; axial: λ tan λ = m_b/M).
#include "satlayout/bus/modal_estimate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

using namespace satlayout::bus;

namespace {

constexpr double kPi = std::numbers::pi;

double bisect(const std::function<double(double)>& f, double lo, double hi) {
  double flo = f(lo);
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi), fm = f(mid);
    if ((fm < 0) == (flo < 0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// Exact first bending frequency of a uniform cantilever (mass mb, EI, L) with tip mass M:
// 1 + cos λ cosh λ + (M/mb) λ (cos λ sinh λ - sin λ cosh λ) = 0, ω = λ² sqrt(EI / (μ L⁴)).
double exact_lateral_hz(double EI, double L, double mb, double M) {
  const double r = M / mb;
  const double lambda = bisect(
      [r](double l) { return 1 + std::cos(l) * std::cosh(l) + r * l * (std::cos(l) * std::sinh(l) - std::sin(l) * std::cosh(l)); },
      1e-3, 1.8751041);
  const double mu = mb / L;
  return lambda * lambda * std::sqrt(EI / (mu * L * L * L * L)) / (2 * kPi);
}

// Exact first axial frequency of a fixed-free bar with tip mass: λ tan λ = mb/M, ω = (λ/L) sqrt(EA/μ).
double exact_axial_hz(double EA, double L, double mb, double M) {
  const double r = mb / M;
  const double lambda = bisect([r](double l) { return l * std::tan(l) - r; }, 1e-9, kPi / 2 - 1e-12);
  return lambda / L * std::sqrt(EA / (mb / L)) / (2 * kPi);
}

BeamModel beam(double mb, double M) {
  BeamModel b = thin_tube_beam(2.8, 0.5, 0.003, 70e9, mb / 2.8);
  b.masses.push_back({M, 2.8});
  return b;
}

}  // namespace

TEST(ModalEstimate, ThinTubeSectionProperties) {
  const BeamModel b = thin_tube_beam(2.0, 0.5, 0.002, 70e9, 10);
  EXPECT_NEAR(b.bending_stiffness, 70e9 * kPi * 0.125 * 0.002, 1e-3);
  EXPECT_NEAR(b.axial_stiffness, 70e9 * 2 * kPi * 0.5 * 0.002, 1e-3);
}

TEST(ModalEstimate, SingleTipMassIsExact) {
  // A massless beam with one mass: the static deflection is the mode, Rayleigh is exact.
  BeamModel b = beam(0, 500);
  b.mass_per_length = 0;
  const double EI = b.bending_stiffness, EA = b.axial_stiffness, L = b.length;
  EXPECT_NEAR(lateral_frequency_hz(b), std::sqrt(3 * EI / (500 * L * L * L)) / (2 * kPi), 1e-9);
  EXPECT_NEAR(axial_frequency_hz(b), std::sqrt(EA / L / 500) / (2 * kPi), 1e-9);
}

TEST(ModalEstimate, TipMassOnUniformBeamMatchesTheFrequencyEquation) {
  for (const double ratio : {0.0, 0.1, 0.5, 1.0, 5.0, 20.0}) {  // M / m_b
    const double mb = 100, M = ratio * mb;
    const BeamModel b = beam(mb, M);
    const double lat = lateral_frequency_hz(b);
    const double ax = axial_frequency_hz(b);
    const double lat_exact = exact_lateral_hz(b.bending_stiffness, b.length, mb, M);
    // Rayleigh's quotient is an upper bound: within 0.5 % in bending, 1 % axially
    // (the uniform bar: sqrt(2.5) against π/2, +0.66 %).
    EXPECT_GE(lat, lat_exact * (1 - 1e-5)) << ratio;
    EXPECT_LT(lat, lat_exact * 1.005) << ratio;
    if (ratio > 0) {
      const double ax_exact = exact_axial_hz(b.axial_stiffness, b.length, mb, M);
      EXPECT_GE(ax, ax_exact * (1 - 1e-5)) << ratio;
      EXPECT_LT(ax, ax_exact * 1.01) << ratio;
    } else {
      // Uniform bar: ω = (π/2L) sqrt(EA/μ).
      const double ax_exact = kPi / (2 * b.length) * std::sqrt(b.axial_stiffness / b.mass_per_length) / (2 * kPi);
      EXPECT_GE(ax, ax_exact * (1 - 1e-5));
      EXPECT_LT(ax, ax_exact * 1.01);
    }
  }
}

TEST(ModalEstimate, MassFurtherOutLowersTheFrequency) {
  BeamModel low = thin_tube_beam(2.8, 0.5, 0.003, 70e9, 20), high = low;
  low.masses.push_back({800, 1.0});
  high.masses.push_back({800, 2.0});
  EXPECT_GT(lateral_frequency_hz(low), lateral_frequency_hz(high));
  EXPECT_GT(axial_frequency_hz(low), axial_frequency_hz(high));
}

TEST(ModalEstimate, RejectsMassOutsideTheBeam) {
  BeamModel b = thin_tube_beam(2.0, 0.5, 0.002, 70e9, 10);
  b.masses.push_back({10, 2.5});
  EXPECT_THROW(lateral_frequency_hz(b), std::invalid_argument);
}
