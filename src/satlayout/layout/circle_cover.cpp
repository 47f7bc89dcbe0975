#include "satlayout/layout/circle_cover.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace satlayout::layout {
namespace {

// A cell of sa x sb has a circumscribed circle of radius ½√(sa² + sb²); it
// reaches beyond the cell's long sides by that radius minus half the short side.
double bulge_of(double sa, double sb) { return 0.5 * std::hypot(sa, sb) - 0.5 * std::min(sa, sb); }

}  // namespace

CircleGrid choose_circle_grid(double a, double b, double accuracy) {
  if (!(a > 0 && b > 0 && accuracy > 0)) throw std::invalid_argument("choose_circle_grid: sizes and accuracy must be positive");
  CircleGrid best{1, 1, bulge_of(a, b)};
  if (best.bulge <= accuracy) return best;
  long best_count = std::numeric_limits<long>::max();
  // For each number of cells across one side, the fewest along the other
  // that meets the accuracy; the bulge only falls as cells get smaller.
  const int limit = 100000;
  for (int nb = 1; nb <= limit; ++nb) {
    const double sb = b / nb;
    if (nb > best_count) break;
    // bulge(sa, sb) <= acc with sa <= sb needs sa >= ... ; with sa >= sb it needs
    // ½√(sa² + sb²) <= acc + ½ sb, i.e. sa <= √((2 acc + sb)² − sb²).
    const double sa_max = std::sqrt((2 * accuracy + sb) * (2 * accuracy + sb) - sb * sb);
    const int na = std::max(1, static_cast<int>(std::ceil(a / sa_max - 1e-12)));
    // Rounding can leave cells narrower than tall; then the other loop order covers it.
    if (bulge_of(a / na, sb) > accuracy * (1 + 1e-12)) continue;
    const long count = static_cast<long>(na) * nb;
    if (count < best_count) {
      best_count = count;
      best = {na, nb, bulge_of(a / na, sb)};
    }
  }
  return best;
}

std::vector<LocalCircle> cover_box(double a, double b, double accuracy) {
  // Fine circles only in the ring of boundary cells: they set the accuracy.
  // The interior (inset by one cell) gets a coarse grid whose bulge is at
  // most one cell, so it stays inside the box: fewer circles, same cover.
  const CircleGrid g = choose_circle_grid(a, b, accuracy);
  const double sa = a / g.na, sb = b / g.nb;
  const double r = 0.5 * std::hypot(sa, sb);
  std::vector<LocalCircle> out;
  for (int i = 0; i < g.na; ++i)
    for (int j = 0; j < g.nb; ++j) {
      const bool ring = i == 0 || j == 0 || i == g.na - 1 || j == g.nb - 1;
      if (ring) out.push_back({Eigen::Vector2d(-0.5 * a + (i + 0.5) * sa, -0.5 * b + (j + 0.5) * sb), r});
    }
  if (g.na >= 3 && g.nb >= 3) {
    const double ia = a - 2 * sa, ib = b - 2 * sb;
    const CircleGrid c = choose_circle_grid(ia, ib, std::min(sa, sb));
    const double ca = ia / c.na, cb = ib / c.nb;
    const double cr = 0.5 * std::hypot(ca, cb);
    for (int i = 0; i < c.na; ++i)
      for (int j = 0; j < c.nb; ++j)
        out.push_back({Eigen::Vector2d(-0.5 * ia + (i + 0.5) * ca, -0.5 * ib + (j + 0.5) * cb), cr});
  }
  return out;
}

}  // namespace satlayout::layout
