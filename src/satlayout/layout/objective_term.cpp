#include "satlayout/layout/penalty_terms.hpp"

namespace satlayout::layout {

ObjectiveTermValue add_objective_term(const Objective& obj, const Eigen::Matrix3d& IC, double Iref, double eta,
                                      MassSensitivity& sens) {
  ObjectiveTermValue f;
  Eigen::Matrix3d& G = sens.d_inertia;
  for (const auto& pl : kBodyPlanes) {
    const double P = -IC(pl[0], pl[1]);  // positive-sum product
    f.merit += obj.w_products * smooth_abs(P, eta) / Iref;
    f.exact += obj.w_products * std::abs(P);
    const double dP = obj.w_products * smooth_abs_slope(P, eta) / Iref;
    G(pl[0], pl[1]) -= 0.5 * dP;
    G(pl[1], pl[0]) -= 0.5 * dP;
  }
  f.merit += obj.w_moments * IC.trace() / Iref;
  f.exact += obj.w_moments * IC.trace();
  G.diagonal().array() += obj.w_moments / Iref;
  return f;
}

}  // namespace satlayout::layout
