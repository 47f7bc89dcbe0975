#include "satlayout/layout/penalty_terms.hpp"

namespace satlayout::layout {

void add_com_box_term(const ComBox& rule, const Eigen::Vector3d& c, double L, ExteriorPenalty& penalty,
                      MassSensitivity& sens) {
  if (!rule.enabled) return;
  for (int k = 0; k < 2; ++k)
    for (double side : {+1.0, -1.0}) {
      const double mu = penalty.other((side * (c[k] - rule.expected[k]) - rule.tolerance[k]) / L);
      sens.d_com[k] += mu * side / L;
    }
}

}  // namespace satlayout::layout
