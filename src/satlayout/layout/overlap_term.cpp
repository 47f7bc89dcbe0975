#include "satlayout/layout/penalty_terms.hpp"

#include "satlayout/core/rotation.hpp"

namespace satlayout::layout {
CircleScene make_circle_scene(const std::vector<std::vector<LocalCircle>>& local, const Pose& q) {
  const std::size_t n = local.size();
  CircleScene s;
  s.first.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) s.first[i + 1] = s.first[i] + local[i].size();
  s.circles.resize(s.first[n]);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Matrix2d R = rotation_2d(q[3 * i + 2]);
    const Eigen::Vector2d p(q[3 * i], q[3 * i + 1]);
    for (std::size_t k = 0; k < local[i].size(); ++k) {
      const Eigen::Vector2d o = R * local[i][k].offset;
      s.circles[s.first[i] + k] = {p + o, Eigen::Vector2d(-o.y(), o.x()), local[i][k].radius};
    }
  }
  return s;
}

void add_overlap_term(const CircleScene& scene, const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                      const Pose& q, const std::vector<double>& bound_radius, double L, ExteriorPenalty& penalty,
                      Pose& grad) {
  const auto& wc = scene.circles;
  for (const auto& [i, j] : pairs) {
    const Eigen::Vector2d pj(q[3 * j], q[3 * j + 1]);
    for (std::size_t a = scene.first[i]; a < scene.first[i + 1]; ++a) {
      // Skip circles of i that cannot reach j's bounding circle.
      const double reach_j = wc[a].radius + bound_radius[j];
      if ((wc[a].w - pj).squaredNorm() >= reach_j * reach_j) continue;
      for (std::size_t b = scene.first[j]; b < scene.first[j + 1]; ++b) {
        Eigen::Vector2d d = wc[a].w - wc[b].w;
        const double reach = wc[a].radius + wc[b].radius;
        const double dist2 = d.squaredNorm();
        if (dist2 >= reach * reach) continue;
        double dist = std::sqrt(dist2);
        if (dist < 1e-15 * L) {  // coincident centres: push apart along x
          d = Eigen::Vector2d(1, 0);
          dist = 0;
        } else {
          d /= dist;
        }
        const double mu = penalty.geometric(reach - dist, L);
        if (mu == 0) continue;
        const Eigen::Vector2d dw = (-mu / L) * d;  // ∂/∂w_a; the opposite for w_b
        add_circle_gradient(grad, i, wc[a], dw);
        add_circle_gradient(grad, j, wc[b], -dw);
      }
    }
  }
}

}  // namespace satlayout::layout
