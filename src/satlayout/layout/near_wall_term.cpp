#include "satlayout/layout/layout_quantities.hpp"
#include "satlayout/layout/penalty_terms.hpp"

namespace satlayout::layout {

void add_near_wall_term(const LayoutSpec& spec, const Pose& q, double L, ExteriorPenalty& penalty, Pose& grad) {
  for (const auto& rule : spec.near_wall) {
    const std::size_t i = rule.component;
    Eigen::Vector2d ddist;
    const double dist = near_wall_distance(spec.domains[spec.components[i].domain], rule.wall,
                                           Eigen::Vector2d(q[3 * i], q[3 * i + 1]), &ddist);
    const double mu = penalty.other((dist - rule.distance) / L);
    if (mu != 0) {
      grad[3 * i] += mu / L * ddist.x();
      grad[3 * i + 1] += mu / L * ddist.y();
    }
  }
}

}  // namespace satlayout::layout
