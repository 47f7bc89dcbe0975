#include "satlayout/layout/layout_quantities.hpp"
#include "satlayout/layout/penalty_terms.hpp"

namespace satlayout::layout {

// The principal axes of a body plane turn by θ = ½ atan2(2 P_ab, I_aa − I_bb),
// so θ <= θmax is 2|P_ab| <= tan 2θmax |I_aa − I_bb|, which stays meaningful
// when I_aa = I_bb. Moments closer than the resolution (gap √(Δ² + 4P²) <= ε)
// leave the axes undefined and count as satisfied, as in the exact check:
// g = min(angle form, gap − ε).
void add_inertia_angle_term(const InertiaAngleRule& rule, const Eigen::Matrix3d& IC, double Iref, double eta,
                            double resolution_base, ExteriorPenalty& penalty, MassSensitivity& sens) {
  if (!rule.enabled) return;
  Eigen::Matrix3d d_eps;
  const double eps = moment_resolution(resolution_base, IC, &d_eps);
  Eigen::Matrix3d& G = sens.d_inertia;
  const double t = std::tan(2 * rule.max_rad);
  for (const auto& pl : kBodyPlanes) {
    const int a = pl[0], b = pl[1];
    const double P = -IC(a, b), D = IC(a, a) - IC(b, b);
    const double g_angle = (2 * smooth_abs(P, eta) - t * smooth_abs(D, eta)) / Iref;
    const double gap = std::sqrt(D * D + 4 * P * P);
    const double g_gap = (gap - eps) / Iref;
    double dP = 0, dD = 0;  // ∂g/∂P, ∂g/∂D
    double g = 0;
    const bool on_gap = g_gap < g_angle;
    if (on_gap) {
      g = g_gap;
      if (gap > 0) {
        dP = 4 * P / gap / Iref;
        dD = D / gap / Iref;
      }
    } else {
      g = g_angle;
      dP = 2 * smooth_abs_slope(P, eta) / Iref;
      dD = -t * smooth_abs_slope(D, eta) / Iref;
    }
    const double mu = penalty.other(g);
    if (mu == 0) continue;
    G(a, b) -= 0.5 * mu * dP;
    G(b, a) -= 0.5 * mu * dP;
    G(a, a) += mu * dD;
    G(b, b) -= mu * dD;
    if (on_gap) G -= (mu / Iref) * d_eps;
  }
}

}  // namespace satlayout::layout
