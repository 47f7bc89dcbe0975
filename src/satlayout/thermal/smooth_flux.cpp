#include "satlayout/thermal/smooth_flux.hpp"

#include "satlayout/core/rotation.hpp"
#include "satlayout/core/validation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace satlayout::thermal {
namespace {

// The C¹ smoothstep from 0 (t <= -1/2) to 1 (t >= 1/2) and its derivative.
struct Step {
  double value, slope;
};
Step smoothstep(double t) {
  const double s = std::clamp(t + 0.5, 0.0, 1.0);
  return {s * s * (3 - 2 * s), 6 * s * (1 - s)};
}

// The softened indicator of [-h, h] with edges of width w, and its derivative in u.
Step soft_box(double u, double h, double w) {
  const Step up = smoothstep((u + h) / w), down = smoothstep((u - h) / w);
  return {up.value - down.value, (up.slope - down.slope) / w};
}

}  // namespace

void validate(const SmoothFluxSettings& s, const std::string& prefix) {
  Violations v;
  v.require_positive(prefix + ".edge_width", s.edge_width, "m");
  v.require_positive(prefix + ".grid_step", s.grid_step, "m");
  v.throw_if_any();
}

SmoothFluxTerm::SmoothFluxTerm(const FluxPanel& panel, double limit, const SmoothFluxSettings& settings)
    : panel_(panel), limit_(limit), settings_(settings) {
  validate(settings, "smooth_flux");
  for (int a = 0; a < 2; ++a) {
    count_[a] = std::max(1, static_cast<int>(std::ceil(panel.size[a] / settings.grid_step - 1e-9)));
    step_[a] = panel.size[a] / count_[a];
  }
  field_ = Eigen::MatrixXd::Zero(count_.y(), count_.x());
}

Eigen::Vector2d SmoothFluxTerm::sample_point(int column, int row) const {
  return {-panel_.size.x() / 2 + (column + 0.5) * step_.x(), -panel_.size.y() / 2 + (row + 0.5) * step_.y()};
}

void SmoothFluxTerm::sample_source(const FluxSource& s, std::vector<Sample>& out) const {
  out.clear();
  const double w = settings_.edge_width;
  const Eigen::Vector2d half = s.size / 2 + Eigen::Vector2d::Constant(panel_.spreading_radius);
  const Eigen::Matrix2d rot = rotation_2d(s.angle);
  const Eigen::Vector2d reach = rot.cwiseAbs() * (half + Eigen::Vector2d::Constant(w / 2));
  int lo[2], hi[2];
  for (int a = 0; a < 2; ++a) {
    const double origin = -panel_.size[a] / 2;
    lo[a] = std::max(0, static_cast<int>(std::floor((s.center[a] - reach[a] - origin) / step_[a] - 0.5)));
    hi[a] = std::min(count_[a] - 1, static_cast<int>(std::ceil((s.center[a] + reach[a] - origin) / step_[a] - 0.5)));
  }
  for (int col = lo[0]; col <= hi[0]; ++col)
    for (int row = lo[1]; row <= hi[1]; ++row) {
      const Eigen::Vector2d local = rot.transpose() * (sample_point(col, row) - s.center);
      const Step fu = soft_box(local.x(), half.x(), w);
      if (fu.value == 0 && fu.slope == 0) continue;
      const Step fv = soft_box(local.y(), half.y(), w);
      if (fv.value == 0 && fv.slope == 0) continue;
      // d(local)/d(center) = -R^T, d(local)/d(angle) = (v, -u).
      const Eigen::Vector2d d_local(fu.slope * fv.value, fu.value * fv.slope);
      const Eigen::Vector2d d_center = -(rot * d_local);
      const double d_angle = d_local.x() * local.y() - d_local.y() * local.x();
      out.push_back({col * count_.y() + row, fu.value * fv.value, {d_center.x(), d_center.y(), d_angle}});
    }
}

double SmoothFluxTerm::evaluate(const std::vector<FluxSource>& sources, std::vector<Eigen::Vector3d>* gradient) {
  const double cell = step_.prod();
  samples_.resize(sources.size());
  std::vector<double> norm(sources.size(), 0.0);  // Z_i = cell Σ_k φ_ik
  field_.setZero();
  double* q = field_.data();
  for (std::size_t i = 0; i < sources.size(); ++i) {
    samples_[i].clear();
    if (!(sources[i].power > 0)) continue;
    sample_source(sources[i], samples_[i]);
    for (const auto& p : samples_[i]) norm[i] += p.phi;
    norm[i] *= cell;
    if (!(norm[i] > 0)) continue;
    for (const auto& p : samples_[i]) q[p.index] += sources[i].power * p.phi / norm[i];
  }
  double penalty = 0;
  Eigen::MatrixXd excess = (field_.array() - limit_).max(0.0).matrix();
  penalty = cell * excess.squaredNorm();
  if (!gradient) return penalty;
  gradient->assign(sources.size(), Eigen::Vector3d::Zero());
  const double* e = excess.data();
  for (std::size_t i = 0; i < sources.size(); ++i) {
    if (!(norm[i] > 0)) continue;
    double e_phi = 0;
    Eigen::Vector3d e_dphi = Eigen::Vector3d::Zero(), dnorm = Eigen::Vector3d::Zero();
    for (const auto& p : samples_[i]) {
      e_phi += e[p.index] * p.phi;
      e_dphi += e[p.index] * p.dphi;
      dnorm += p.dphi;
    }
    dnorm *= cell;
    (*gradient)[i] = 2 * cell * sources[i].power / norm[i] * (e_dphi - e_phi * dnorm / norm[i]);
  }
  return penalty;
}

}  // namespace satlayout::thermal
