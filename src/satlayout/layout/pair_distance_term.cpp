#include "satlayout/layout/penalty_terms.hpp"

namespace satlayout::layout {

void add_pair_distance_term(const LayoutSpec& spec, const Pose& q, double L, ExteriorPenalty& penalty, Pose& grad) {
  auto pair_rule = [&](const PairRule& rule, double sign) {
    const Eigen::Vector2d d(q[3 * rule.a] - q[3 * rule.b], q[3 * rule.a + 1] - q[3 * rule.b + 1]);
    const double dist = d.norm();
    const double mu = penalty.other(sign * (dist - rule.distance) / L);
    if (mu == 0 || dist == 0) return;
    const Eigen::Vector2d g = (mu * sign / L / dist) * d;
    grad[3 * rule.a] += g.x();
    grad[3 * rule.a + 1] += g.y();
    grad[3 * rule.b] -= g.x();
    grad[3 * rule.b + 1] -= g.y();
  };
  for (const auto& rule : spec.near) pair_rule(rule, +1);
  for (const auto& rule : spec.far) pair_rule(rule, -1);
}

}  // namespace satlayout::layout
