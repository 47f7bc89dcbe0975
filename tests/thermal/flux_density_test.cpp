#include "satlayout/thermal/flux_density.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <set>

using namespace satlayout::thermal;

namespace {

FluxSource box(double u, double v, double a, double b, double power, double angle = 0) {
  return {{u, v}, {a, b}, angle, power};
}

// The density on a fine grid, an independent lower bound of the maximum
// (each sample is a point of the panel).
double grid_max(const FluxPanel& panel, const std::vector<FluxSource>& s, int n) {
  double best = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector2d p(-panel.size.x() / 2 + panel.size.x() * (i + 0.5) / n,
                              -panel.size.y() / 2 + panel.size.y() * (j + 0.5) / n);
      best = std::max(best, flux_density_at(panel, s, p));
    }
  return best;
}

// For axis-aligned units the density is constant on the cells of the grid
// of all grown edges (and the panel's): the exact maximum by enumeration.
double cell_max(const FluxPanel& panel, const std::vector<FluxSource>& s) {
  std::vector<double> us{-panel.size.x() / 2, panel.size.x() / 2}, vs{-panel.size.y() / 2, panel.size.y() / 2};
  for (const auto& x : s) {
    const Eigen::Vector2d h = x.size / 2 + Eigen::Vector2d::Constant(panel.spreading_radius);
    us.push_back(std::clamp(x.center.x() - h.x(), -panel.size.x() / 2, panel.size.x() / 2));
    us.push_back(std::clamp(x.center.x() + h.x(), -panel.size.x() / 2, panel.size.x() / 2));
    vs.push_back(std::clamp(x.center.y() - h.y(), -panel.size.y() / 2, panel.size.y() / 2));
    vs.push_back(std::clamp(x.center.y() + h.y(), -panel.size.y() / 2, panel.size.y() / 2));
  }
  std::sort(us.begin(), us.end()), std::sort(vs.begin(), vs.end());
  double best = 0;
  for (std::size_t i = 0; i + 1 < us.size(); ++i)
    for (std::size_t j = 0; j + 1 < vs.size(); ++j) {
      if (us[i + 1] - us[i] < 1e-12 || vs[j + 1] - vs[j] < 1e-12) continue;
      best = std::max(best, flux_density_at(panel, s, {(us[i] + us[i + 1]) / 2, (vs[j] + vs[j + 1]) / 2}));
    }
  return best;
}

// The intersection of two convex counter-clockwise polygons (A clipped by each edge of B).
std::vector<Eigen::Vector2d> intersect(std::vector<Eigen::Vector2d> a, const std::vector<Eigen::Vector2d>& b) {
  for (std::size_t k = 0; k < b.size() && !a.empty(); ++k) {
    const Eigen::Vector2d p = b[k], e = b[(k + 1) % b.size()] - b[k];
    const auto side = [&](const Eigen::Vector2d& x) { return e.x() * (x - p).y() - e.y() * (x - p).x(); };
    std::vector<Eigen::Vector2d> out;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const Eigen::Vector2d &x = a[i], &y = a[(i + 1) % a.size()];
      const double sx = side(x), sy = side(y);
      if (sx >= 0) out.push_back(x);
      if ((sx < 0) != (sy < 0) && sx != sy) out.push_back(x + (y - x) * (sx / (sx - sy)));
    }
    a = out;
  }
  return a;
}

}  // namespace

TEST(FluxDensity, OneUnitSpreadsOverItsGrownFootprintClippedToThePanel) {
  const FluxPanel panel{{2.0, 1.5}, 0.1};
  const FluxSource s = box(0, 0, 0.3, 0.2, 100);
  EXPECT_NEAR(footprint_flux_density(s), 100 / 0.06, 1e-9);
  const FluxPeak p = max_flux_density(panel, {s});
  EXPECT_NEAR(p.density, 100 / (0.5 * 0.4), 1e-9);
  EXPECT_EQ(p.sources, std::vector<int>{0});
  // Against the panel's corner: the grown footprint is cut by two edges.
  const FluxSource corner = box(-1.0 + 0.15, -0.75 + 0.1, 0.3, 0.2, 100);
  EXPECT_NEAR(max_flux_density(panel, {corner}).density, 100 / (0.4 * 0.3), 1e-9);
  EXPECT_NEAR(polygon_area(spread_polygon(panel, corner)), 0.4 * 0.3, 1e-12);
  // Turned by 90 degrees: a and b swap.
  const FluxSource turned = box(0, 0, 0.3, 0.2, 100, std::numbers::pi / 2);
  EXPECT_NEAR(max_flux_density(panel, {turned}).density, 100 / 0.2, 1e-9);
  EXPECT_NEAR(flux_density_at(panel, {turned}, {0.0, 0.24}), 500, 1e-9);  // 0.15 + 0.1 along v
  EXPECT_DOUBLE_EQ(flux_density_at(panel, {turned}, {0.0, 0.26}), 0);
}

TEST(FluxDensity, OverlappingSpreadsAddAndTheRegionIsNamed) {
  const FluxPanel panel{{2.0, 1.5}, 0.1};
  // Gap 0.1 m < 2R: the grown footprints overlap in a 0.1 m strip.
  const std::vector<FluxSource> s{box(-0.2, 0, 0.3, 0.3, 100), box(0.2, 0, 0.3, 0.3, 50), box(0.8, 0.5, 0.1, 0.1, 1)};
  const double q1 = 100 / 0.25, q2 = 50 / 0.25;
  const FluxPeak p = max_flux_density(panel, s);
  EXPECT_NEAR(p.density, q1 + q2, 1e-9);
  EXPECT_EQ(p.sources, (std::vector<int>{0, 1}));
  EXPECT_NEAR(p.where.x(), 0.0, 0.05 + 1e-9);
  EXPECT_NEAR(cell_max(panel, s), p.density, 1e-9);
  // Apart by more than 2R: no overlap, the larger alone.
  const std::vector<FluxSource> apart{box(-0.4, 0, 0.3, 0.3, 100), box(0.4, 0, 0.3, 0.3, 50)};
  EXPECT_NEAR(max_flux_density(panel, apart).density, q1, 1e-9);
  // Touching grown edges (gap exactly 2R) meet on a line only: no added density.
  const std::vector<FluxSource> touching{box(-0.25, 0, 0.3, 0.3, 100), box(0.25, 0, 0.3, 0.3, 50)};
  EXPECT_NEAR(max_flux_density(panel, touching).density, q1, 1e-9);
}

// Three strips turned by 0, 60 and 120 degrees around a triangle: each pair
// overlaps, no point holds all three (convex sets need not meet when they
// pairwise meet; the maximum is a pair's sum, not the three's).
TEST(FluxDensity, PairwiseOverlapsWithoutACommonPointGiveAPairsSum) {
  const FluxPanel panel{{4.0, 4.0}, 0.0};
  std::vector<FluxSource> s;
  const double r = 0.6;  // the strips' distance from the centre, beyond their half width
  for (int k = 0; k < 3; ++k) {
    const double a = k * 2 * std::numbers::pi / 3;
    const Eigen::Vector2d normal(std::cos(a + std::numbers::pi / 2), std::sin(a + std::numbers::pi / 2));
    s.push_back({r * normal, {3.0, 0.2}, a, 0.6 * (k + 1)});  // density (k + 1)
  }
  const FluxPeak p = max_flux_density(panel, s);
  EXPECT_NEAR(p.density, 2 + 3, 1e-9);
  EXPECT_EQ(p.sources, (std::vector<int>{1, 2}));
  EXPECT_LE(grid_max(panel, s, 400), p.density + 1e-9);
  EXPECT_GT(grid_max(panel, s, 400), p.density - 1e-9);  // the pair region is wide enough to be sampled
}

TEST(FluxDensity, RandomLayoutsAgreeWithTheCellEnumerationAndTheGrid) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-0.9, 0.9), size(0.05, 0.4), power(1, 80), angle(0, 2 * std::numbers::pi);
  const FluxPanel panel{{2.0, 1.8}, 0.08};
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<FluxSource> aligned, turned;
    for (int i = 0; i < 12; ++i) {
      const FluxSource s = box(pos(rng), 0.9 * pos(rng), size(rng), size(rng), power(rng));
      aligned.push_back(s);
      turned.push_back(s);
      turned.back().angle = trial % 2 ? angle(rng) : std::numbers::pi / 2 * (i % 4);
    }
    const double exact = max_flux_density(panel, aligned).density;
    EXPECT_NEAR(exact, cell_max(panel, aligned), 1e-9 * exact) << trial;
    const FluxPeak t = max_flux_density(panel, turned);
    EXPECT_LE(grid_max(panel, turned, 150), t.density * (1 + 1e-12)) << trial;
    // The region found is real: the spreads it names have a common part of
    // positive area, and their densities sum to the maximum.
    std::vector<Eigen::Vector2d> common = spread_polygon(panel, turned[t.sources.front()]);
    double sum = 0;
    for (const int i : t.sources) {
      common = intersect(common, spread_polygon(panel, turned[i]));
      sum += turned[i].power / polygon_area(spread_polygon(panel, turned[i]));
    }
    EXPECT_GT(polygon_area(common), 1e-12) << trial;
    EXPECT_NEAR(sum, t.density, 1e-9 * t.density) << trial;
    EXPECT_GE(flux_density_at(panel, turned, t.where), t.density * (1 - 1e-12)) << trial;
  }
}
