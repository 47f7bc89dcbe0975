#include "satlayout/layout/penalty_terms.hpp"

#include "satlayout/core/rotation.hpp"
#include "satlayout/layout/exact_geometry.hpp"

namespace satlayout::layout {
namespace {

// ∂/∂p of the signed distance from p to the rectangle (> 0 outside), whose
// value is signed_separation(r, point): along the outward normal of the
// nearest side inside, towards p from the nearest point outside.
Eigen::Vector2d point_rect_distance_gradient(const Rect& r, const Eigen::Vector2d& p) {
  const Eigen::Matrix2d R = rotation_2d(r.angle);
  const Eigen::Vector2d u = R.transpose() * (p - r.center);
  const Eigen::Vector2d sgn(u.x() >= 0 ? 1.0 : -1.0, u.y() >= 0 ? 1.0 : -1.0);
  const Eigen::Vector2d q = u.cwiseAbs() - r.half_size;
  if (q.x() > 0 || q.y() > 0) {
    const Eigen::Vector2d out = q.cwiseMax(0.0);
    return R * sgn.cwiseProduct(out) / out.norm();
  }
  if (q.x() > q.y()) return R * Eigen::Vector2d(sgn.x(), 0);
  return R * Eigen::Vector2d(0, sgn.y());
}

}  // namespace

void add_domain_term(const LayoutSpec& spec, const CircleScene& scene, double L, ExteriorPenalty& penalty,
                     Pose& grad) {
  const std::size_t n = spec.components.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Domain& dom = spec.domains[spec.components[i].domain];
    for (std::size_t a = scene.first[i]; a < scene.first[i + 1]; ++a) {
      const WorldCircle& c = scene.circles[a];
      if (const auto* oc = std::get_if<Circle>(&dom.outline)) {
        const Eigen::Vector2d d = c.w - oc->center;
        const double dist = d.norm();
        const double mu = penalty.geometric(dist + c.radius - oc->radius, L);
        if (mu != 0 && dist > 0) add_circle_gradient(grad, i, c, (mu / L / dist) * d);
      } else {
        const auto& rc = std::get<Rect>(dom.outline);
        const Eigen::Matrix2d R = rotation_2d(rc.angle);
        const Eigen::Vector2d u = R.transpose() * (c.w - rc.center);
        for (int axis = 0; axis < 2; ++axis)
          for (int side : {+1, -1}) {
            const double mu = penalty.geometric(side * u[axis] + c.radius - rc.half_size[axis], L);
            if (mu != 0) add_circle_gradient(grad, i, c, (mu / L * side) * R.col(axis));
          }
      }
      for (const auto& ko : dom.keep_outs) {
        if (const auto* kc = std::get_if<Circle>(&ko)) {
          const Eigen::Vector2d d = c.w - kc->center;
          const double dist = d.norm();
          const double mu = penalty.geometric(kc->radius + c.radius - dist, L);
          if (mu != 0) {
            const Eigen::Vector2d dir = dist > 1e-15 * L ? Eigen::Vector2d(d / dist) : Eigen::Vector2d(1, 0);
            add_circle_gradient(grad, i, c, (-mu / L) * dir);
          }
        } else {
          // The exact signed distance of the centre (a circle of radius 0).
          const Rect& rk = std::get<Rect>(ko);
          const double sd = signed_separation(rk, Circle{c.w, 0.0});
          const double mu = penalty.geometric(c.radius - sd, L);
          if (mu != 0) add_circle_gradient(grad, i, c, (-mu / L) * point_rect_distance_gradient(rk, c.w));
        }
      }
    }
  }
}

}  // namespace satlayout::layout
