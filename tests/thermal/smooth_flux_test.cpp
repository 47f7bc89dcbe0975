#include "satlayout/thermal/smooth_flux.hpp"

#include "satlayout/core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace satlayout;
using namespace satlayout::thermal;

namespace {

const FluxPanel kPanel{{1.6, 1.2}, 0.08};

std::vector<FluxSource> layout(std::mt19937& rng, int n, bool turn) {
  std::uniform_real_distribution<double> u(-0.7, 0.7), v(-0.5, 0.5), size(0.1, 0.35), power(10, 120),
      angle(0, 2 * std::numbers::pi);
  std::vector<FluxSource> s;
  for (int i = 0; i < n; ++i) s.push_back({{u(rng), v(rng)}, {size(rng), size(rng)}, turn ? angle(rng) : 0.0, power(rng)});
  return s;
}

}  // namespace

TEST(SmoothFlux, EachUnitsSamplesCarryExactlyItsPower) {
  std::mt19937 rng(3);
  const auto s = layout(rng, 8, true);
  SmoothFluxTerm term(kPanel, 1e9, {0.03, 0.01});
  EXPECT_EQ(term.evaluate(s), 0);  // nothing above the limit
  double total = 0, power = 0;
  for (const auto& x : s) power += x.power;
  total = term.field().sum() * term.spacing().prod();
  EXPECT_NEAR(total, power, 1e-9 * power);
}

// As the edge width and the grid step shrink, the smooth field's largest
// sample tends to the exact maximum of flux_density.hpp. The two spreads
// overlap over a strip 0.01 m wide (u in [0.02, 0.03]), where the softened
// edges cut the peak while the width is comparable to the strip.
TEST(SmoothFlux, TheSmoothMaximumTendsToTheExactOne) {
  const std::vector<FluxSource> s{{{-0.2, 0}, {0.3, 0.3}, 0, 100}, {{0.25, 0.05}, {0.3, 0.25}, 0, 50}};
  const double exact = max_flux_density(kPanel, s).density;
  EXPECT_NEAR(exact, 100 / (0.46 * 0.46) + 50 / (0.46 * 0.41), 1e-9);  // both plateaus in the strip
  std::vector<double> errors;
  for (const double w : {0.04, 0.02, 0.01, 0.005}) {
    SmoothFluxTerm term(kPanel, 0, {w, w / 4});
    term.evaluate(s);
    errors.push_back(std::abs(term.field().maxCoeff() - exact));
  }
  EXPECT_GT(errors.front(), 0.05 * exact);  // a wide edge flattens the strip's peak
  for (std::size_t k = 1; k < errors.size(); ++k) EXPECT_LE(errors[k], errors[k - 1] + 1e-9 * exact) << k;
  EXPECT_LT(errors.back(), 0.01 * exact);
}

TEST(SmoothFlux, ThePenaltyIsTheSquaredExcessIntegratedOverThePanel) {
  const std::vector<FluxSource> one{{{0, 0}, {0.3, 0.3}, 0, 100}};
  SmoothFluxTerm below(kPanel, 500, {0.02, 0.01});
  EXPECT_EQ(below.evaluate(one), 0);
  SmoothFluxTerm above(kPanel, 300, {0.02, 0.01});
  const double phi = above.evaluate(one);
  const Eigen::MatrixXd excess = (above.field().array() - 300).max(0.0).matrix();
  EXPECT_NEAR(phi, above.spacing().prod() * excess.squaredNorm(), 1e-12 * phi);
  // Plateau 100 / 0.46^2 = 472.6 W/m^2 over about (0.46 - 0.02)^2: Φ ≈ 172.6^2 x 0.19.
  EXPECT_NEAR(phi, std::pow(100 / (0.46 * 0.46) - 300, 2) * 0.44 * 0.44, 0.15 * phi);
}

// ∂Φ/∂(u, v, angle) of every unit against central differences, with
// rotated units, units at the panel's edges (their samples clipped) and
// overlaps.
TEST(SmoothFlux, TheGradientMatchesFiniteDifferences) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 6; ++trial) {
    auto s = layout(rng, 7, trial % 2 == 1);
    s[0].center = {0.75, 0.5};  // over the corner
    SmoothFluxTerm term(kPanel, 400, {0.03, 0.01});
    std::vector<Eigen::Vector3d> g;
    const double phi = term.evaluate(s, &g);
    ASSERT_GT(phi, 0);
    for (std::size_t i = 0; i < s.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        const double h = 1e-6;
        auto plus = s, minus = s;
        (k < 2 ? plus[i].center[k] : plus[i].angle) += h;
        (k < 2 ? minus[i].center[k] : minus[i].angle) -= h;
        const double fd = (term.evaluate(plus) - term.evaluate(minus)) / (2 * h);
        EXPECT_NEAR(g[i][k], fd, 1e-5 * std::max(1.0, std::abs(fd)) + 1e-7 * phi) << trial << " " << i << " " << k;
      }
  }
}

TEST(SmoothFlux, SettingsAreValidated) {
  try {
    SmoothFluxTerm term(kPanel, 1, {0, -1});
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("smooth_flux.edge_width = 0: must be positive (m)"), std::string::npos) << msg;
    EXPECT_NE(msg.find("smooth_flux.grid_step = -1: must be positive (m)"), std::string::npos) << msg;
  }
}
