#include "satlayout/layout/layout_quantities.hpp"
#include "satlayout/layout/penalty_terms.hpp"

namespace satlayout::layout {

void add_stability_term(const StabilityRule& rule, const Eigen::Matrix3d& IC, ExteriorPenalty& penalty,
                        MassSensitivity& sens) {
  if (rule.region == StabilityRegion::none) return;
  const auto g = stability_terms_with_derivatives(rule.region, IC(0, 0), IC(1, 1), IC(2, 2));
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (!rule.include[k]) continue;
    const double mu = penalty.other(g[k].value);
    sens.d_inertia.diagonal() += mu * g[k].d_moments;
  }
}

}  // namespace satlayout::layout
