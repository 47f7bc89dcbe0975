// The finite-circle cover of a box: it contains the box, bulges by at most
// the accuracy, and uses the fewest cells for that accuracy.
#include <gtest/gtest.h>

#include "satlayout/layout/circle_cover.hpp"

#include <cmath>

using namespace satlayout::layout;

namespace {

// Largest distance from the box of any point of the circles' union.
double max_bulge(const std::vector<LocalCircle>& cs, double a, double b) {
  double worst = 0;
  for (const auto& c : cs)
    for (int k = 0; k < 720; ++k) {
      const double t = 2 * M_PI * k / 720;
      const Eigen::Vector2d p = c.offset + c.radius * Eigen::Vector2d(std::cos(t), std::sin(t));
      const Eigen::Vector2d out = (p.cwiseAbs() - Eigen::Vector2d(a / 2, b / 2)).cwiseMax(0.0);
      worst = std::max(worst, out.norm());
    }
  return worst;
}

bool covered(const std::vector<LocalCircle>& cs, const Eigen::Vector2d& p) {
  for (const auto& c : cs)
    if ((p - c.offset).norm() <= c.radius * (1 + 1e-12)) return true;
  return false;
}

}  // namespace

TEST(CircleCover, CoversTheBoxAndBulgesWithinTheAccuracy) {
  for (auto [a, b, acc] : {std::tuple{0.4, 0.3, 0.005}, {1.005, 0.151, 0.005}, {0.3, 0.12, 0.01}, {0.05, 0.05, 0.02},
                           {0.2, 0.02, 0.001}}) {
    const auto cs = cover_box(a, b, acc);
    ASSERT_FALSE(cs.empty());
    for (int i = 0; i <= 60; ++i)
      for (int j = 0; j <= 60; ++j) {
        const Eigen::Vector2d p(-a / 2 + a * i / 60, -b / 2 + b * j / 60);
        ASSERT_TRUE(covered(cs, p)) << a << " x " << b << " at " << p.transpose();
      }
    EXPECT_LE(max_bulge(cs, a, b), acc * (1 + 1e-3)) << a << " x " << b;
    const CircleGrid g = choose_circle_grid(a, b, acc);
    EXPECT_LE(g.bulge, acc);
    // The ring of boundary cells plus a coarse interior: fewer circles than the full grid.
    EXPECT_LE(cs.size(), static_cast<std::size_t>(g.na * g.nb));
  }
}

TEST(CircleCover, GridIsTheSmallestMeetingTheAccuracy) {
  for (auto [a, b, acc] : {std::tuple{0.4, 0.3, 0.005}, {0.3, 0.12, 0.01}, {0.1, 0.08, 0.004}}) {
    const CircleGrid g = choose_circle_grid(a, b, acc);
    for (int na = 1; na <= 60; ++na)
      for (int nb = 1; nb <= 60; ++nb) {
        const double sa = a / na, sb = b / nb;
        const double bulge = 0.5 * std::hypot(sa, sb) - 0.5 * std::min(sa, sb);
        if (bulge <= acc) {
          EXPECT_GE(na * nb, g.na * g.nb) << na << " x " << nb;
        }
      }
  }
}

TEST(CircleCover, CoarseAccuracyGivesOneCircle) {
  const auto cs = cover_box(0.3, 0.2, 1.0);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_NEAR(cs[0].radius, 0.5 * std::hypot(0.3, 0.2), 1e-15);
  EXPECT_THROW(choose_circle_grid(0.3, 0.2, 0), std::invalid_argument);
}
