#include "satlayout/layout/layout_quantities.hpp"

#include "satlayout/core/rotation.hpp"

#include <algorithm>
#include <cmath>

namespace satlayout::layout {

double circumradius(const Footprint& f) {
  if (const auto* c = std::get_if<Circle>(&f)) return c->radius;
  return std::get<Rect>(f).half_size.norm();
}

double length_scale(const LayoutSpec& spec) {
  double L = 0;
  for (const auto& d : spec.domains) L = std::max(L, circumradius(d.outline));
  return L;
}

double component_mass(const LayoutSpec& spec) {
  double m = 0;
  for (const auto& c : spec.components) m += c.mass;
  return m;
}

double com_box_excess(const ComBox& box, const Eigen::Vector2d& c) {
  return ((c - box.expected).cwiseAbs() - box.tolerance).cwiseMax(0.0).maxCoeff();
}

double moment_resolution_base(const LayoutSpec& spec) {
  return 2 * component_mass(spec) * length_scale(spec) * spec.tolerance;
}

double moment_resolution(double base, const Eigen::Matrix3d& I, Eigen::Matrix3d* d_inertia) {
  // The 1e-12 I_max floor is the eigen-solver's round-off; it decides only
  // when the tolerance is (nearly) 0 (docs/layout.md).
  constexpr double kRoundOff = 1e-12;
  Eigen::Index k = 0;
  const double floor = kRoundOff * I.diagonal().cwiseAbs().maxCoeff(&k);
  if (d_inertia) {
    d_inertia->setZero();
    if (floor > base) (*d_inertia)(k, k) = kRoundOff * (I(k, k) >= 0 ? 1.0 : -1.0);
  }
  return std::max(base, floor);
}

double moment_resolution(const LayoutSpec& spec, const Eigen::Matrix3d& I) {
  return moment_resolution(moment_resolution_base(spec), I);
}

double near_wall_distance(const Domain& dom, Wall wall, const Eigen::Vector2d& p, Eigen::Vector2d* grad) {
  if (const auto* oc = std::get_if<Circle>(&dom.outline)) {
    const Eigen::Vector2d d = p - oc->center;
    const double nd = d.norm();
    if (grad) *grad = nd > 0 ? Eigen::Vector2d(-d / nd) : Eigen::Vector2d::Zero();
    return oc->radius - nd;
  }
  const auto& rc = std::get<Rect>(dom.outline);
  const Eigen::Matrix2d R = rotation_2d(rc.angle);
  const Eigen::Vector2d u = R.transpose() * (p - rc.center);
  const int axis = (wall == Wall::plus_x || wall == Wall::minus_x) ? 0 : 1;
  const double side = (wall == Wall::plus_x || wall == Wall::plus_y) ? 1.0 : -1.0;
  if (grad) *grad = -side * R.col(axis);
  return rc.half_size[axis] - side * u[axis];
}

std::vector<StabilityTerm> stability_terms_with_derivatives(StabilityRegion region, double A, double B, double C) {
  std::vector<StabilityTerm> g;
  auto add = [&](double v, double dA, double dB, double dC) { g.push_back({v, Eigen::Vector3d(dA, dB, dC)}); };
  add((C - A) / A, -C / (A * A), 0, 1 / A);  // g7, eq. 15
  if (region == StabilityRegion::a) {
    add((C - B) / B, 0, -C / (B * B), 1 / B);
    add((A - B) / B, 1 / B, -A / (B * B), 0);
    add((B - A - C) / (A + C), -B / ((A + C) * (A + C)), 1 / (A + C), -B / ((A + C) * (A + C)));
  } else {
    add((B - C) / C, 0, 1 / C, -B / (C * C));
    add((B - A) / A, -B / (A * A), 1 / A, 0);
    add((A - B - C) / (B + C), 1 / (B + C), -A / ((B + C) * (B + C)), -A / ((B + C) * (B + C)));
    const double sx = (B - C) / A, sz = (B - A) / C;
    const double v = -(sx * sx * (9 + sz * sz + 6 * sz) + sx * (6 - 14 * sz) + 1);
    const double gsx = -(2 * sx * (9 + sz * sz + 6 * sz) + 6 - 14 * sz);
    const double gsz = -(sx * sx * (2 * sz + 6) - 14 * sx);
    add(v, gsx * (-(B - C) / (A * A)) + gsz * (-1 / C), gsx / A + gsz / C, gsx * (-1 / A) + gsz * (-(B - A) / (C * C)));
  }
  return g;
}

std::vector<double> stability_terms(StabilityRegion region, double A, double B, double C) {
  std::vector<double> v;
  for (const auto& t : stability_terms_with_derivatives(region, A, B, C)) v.push_back(t.value);
  return v;
}

}  // namespace satlayout::layout
