#include "satlayout/layout/penalty_terms.hpp"

#include "satlayout/core/rotation.hpp"
#include "satlayout/layout/exact_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace satlayout::layout {
namespace {

// ∂/∂p of the signed distance from p to the rectangle (> 0 outside), whose
// value is signed_separation(r, point): along the outward normal of the
// nearest side inside, towards p from the nearest point outside.
// R = rotation_2d(r.angle).
Eigen::Vector2d point_rect_distance_gradient(const Rect& r, const Eigen::Matrix2d& R, const Eigen::Vector2d& p) {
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

// Circle c of component i inside the outline; `R` the rotation of a
// rectangular outline and `sides` the bits (axis, side) of its sides to
// measure (both unused for a round one).
constexpr unsigned kAllSides = 0b1111;
unsigned side_bit(int axis, int side) { return 1u << (2 * axis + (side > 0 ? 0 : 1)); }
void add_outline(const Footprint& outline, const Eigen::Matrix2d& R, unsigned sides, std::size_t i,
                 const WorldCircle& c, double L, ExteriorPenalty& penalty, Pose& grad) {
  if (const auto* oc = std::get_if<Circle>(&outline)) {
    const Eigen::Vector2d d = c.w - oc->center;
    const double dist = d.norm();
    const double mu = penalty.geometric(dist + c.radius - oc->radius, L);
    if (mu != 0 && dist > 0) add_circle_gradient(grad, i, c, (mu / L / dist) * d);
    return;
  }
  const auto& rc = std::get<Rect>(outline);
  const Eigen::Vector2d u = R.transpose() * (c.w - rc.center);
  for (int axis = 0; axis < 2; ++axis)
    for (int side : {+1, -1}) {
      if (!(sides & side_bit(axis, side))) continue;
      const double mu = penalty.geometric(side * u[axis] + c.radius - rc.half_size[axis], L);
      if (mu != 0) add_circle_gradient(grad, i, c, (mu / L * side) * R.col(axis));
    }
}

// Circle c of component i outside the keep-out; `R` the rotation of a
// rectangular one; `prune`: skip a circle clear of it by a cheaper test.
void add_keep_out(const Footprint& ko, const Eigen::Matrix2d& R, bool prune, std::size_t i, const WorldCircle& c,
                  double L, ExteriorPenalty& penalty, Pose& grad) {
  if (const auto* kc = std::get_if<Circle>(&ko)) {
    const Eigen::Vector2d d = c.w - kc->center;
    const double dist = d.norm();
    const double mu = penalty.geometric(kc->radius + c.radius - dist, L);
    if (mu != 0) {
      const Eigen::Vector2d dir = dist > 1e-15 * L ? Eigen::Vector2d(d / dist) : Eigen::Vector2d(1, 0);
      add_circle_gradient(grad, i, c, (-mu / L) * dir);
    }
    return;
  }
  // The exact signed distance of the centre (a circle of radius 0), which is
  // at least the centre's excess along either axis: at r or more outside
  // along one, the circle is clear (and the distance's hypot is spared).
  const Rect& rk = std::get<Rect>(ko);
  const Eigen::Vector2d d = c.w - rk.center;
  if (prune &&
      std::max(std::abs(d.dot(R.col(0))) - rk.half_size.x(), std::abs(d.dot(R.col(1))) - rk.half_size.y()) >=
          c.radius)
    return;
  const double sd = separation(rk, R, Circle{c.w, 0.0});
  const double mu = penalty.geometric(c.radius - sd, L);
  if (mu != 0) add_circle_gradient(grad, i, c, (-mu / L) * point_rect_distance_gradient(rk, R, c.w));
}

// Signed distance of the point p from the keep-out (> 0 outside).
double centre_separation(const Footprint& ko, const Eigen::Matrix2d& R, const Eigen::Vector2d& p) {
  if (const auto* kc = std::get_if<Circle>(&ko)) return (p - kc->center).norm() - kc->radius;
  return separation(std::get<Rect>(ko), R, Circle{p, 0.0});
}

// Whether the part's extent rectangle (centre p, frame t, half sides h)
// comes within `slack` of the keep-out (R its rotation).
bool reaches_keep_out(const Footprint& ko, const Eigen::Matrix2d& R, const Eigen::Vector2d& p,
                      const Eigen::Vector2d& t, const Eigen::Vector2d& h, double slack) {
  if (const auto* kc = std::get_if<Circle>(&ko)) return disc_reaches_rectangle(kc->center - p, kc->radius + slack, t, h);
  const Rect& rk = std::get<Rect>(ko);
  return !rectangles_apart(p - rk.center, t, h, R.col(0), rk.half_size, slack);
}

Eigen::Matrix2d footprint_rotation(const Footprint& f) {
  const auto* r = std::get_if<Rect>(&f);
  return r ? rotation_2d(r->angle) : Eigen::Matrix2d::Identity();
}

}  // namespace

DomainFrames domain_frames(const LayoutSpec& spec) {
  DomainFrames frames;
  for (const Domain& dom : spec.domains) {
    frames.outline.push_back(footprint_rotation(dom.outline));
    frames.keep_outs.emplace_back();
    for (const Footprint& ko : dom.keep_outs) frames.keep_outs.back().push_back(footprint_rotation(ko));
  }
  return frames;
}

namespace {

// Part i's boundary entries at q onto `out`. Every circle of a part lies
// within bound_radius of its centre p and within its extent rectangle
// (half_extent in the part's frame): a part clear of a boundary (a side of
// a rectangular outline, a round rim, a keep-out) by more than the skin by
// either bound skips it for all its circles (the rectangle is what prunes a
// long box lying along a wall or beside a keep-out, whose bounding circle
// is wide); then each circle's own depths. Every boundary measure is
// 1-Lipschitz in the circle centre, so a boundary left out of a circle's
// entry is at least `skin` away.
void append_part_boundary(const LayoutSpec& spec, const DomainFrames& frames, const CircleScene& scene,
                          const Pose& q, const std::vector<double>& bound_radius,
                          const std::vector<Eigen::Vector2d>& half_extent, double skin, std::size_t i,
                          std::vector<BoundaryContact>& out) {
  const std::size_t d = spec.components[i].domain;
  const Domain& dom = spec.domains[d];
  const Eigen::Matrix2d& R = frames.outline[d];
  const Eigen::Vector2d p(q[3 * i], q[3 * i + 1]);
  const double b = bound_radius[i];
  const Eigen::Vector2d& t = scene.turn[i];
  const Eigen::Vector2d& h = half_extent[i];
  const bool many_keep_outs = dom.keep_outs.size() > 64;
  std::uint64_t near_keep_outs = 0;
  for (std::size_t k = 0; k < dom.keep_outs.size() && k < 64; ++k)
    if (b - centre_separation(dom.keep_outs[k], frames.keep_outs[d][k], p) > -skin &&
        reaches_keep_out(dom.keep_outs[k], frames.keep_outs[d][k], p, t, h, skin))
      near_keep_outs |= std::uint64_t{1} << k;
  const auto* oc = std::get_if<Circle>(&dom.outline);
  bool near_rim = false;
  if (oc) {
    near_rim = (p - oc->center).norm() + b - oc->radius > -skin;
  } else {
    const auto& rc = std::get<Rect>(dom.outline);
    const Eigen::Vector2d u = R.transpose() * (p - rc.center);
    const Eigen::Vector2d ex(t.x() * h.x(), t.y() * h.x()), ey(-t.y() * h.y(), t.x() * h.y());
    for (int axis = 0; axis < 2; ++axis) {
      const double along = std::min(b, std::abs(R.col(axis).dot(ex)) + std::abs(R.col(axis).dot(ey)));
      near_rim = near_rim || std::abs(u[axis]) + along - rc.half_size[axis] > -skin;
    }
  }
  if (!near_rim && near_keep_outs == 0 && !many_keep_outs) return;
  for (std::size_t a = scene.first[i]; a < scene.first[i + 1]; ++a) {
    const WorldCircle& c = scene.circles[a];
    unsigned sides = 0;
    if (oc) {
      if ((c.w - oc->center).norm() + c.radius - oc->radius > -skin) sides = kAllSides;
    } else {
      const auto& rc = std::get<Rect>(dom.outline);
      const Eigen::Vector2d u = R.transpose() * (c.w - rc.center);
      for (int axis = 0; axis < 2; ++axis)
        for (int side : {+1, -1})
          if (side * u[axis] + c.radius - rc.half_size[axis] > -skin) sides |= side_bit(axis, side);
    }
    std::uint64_t keep_outs = 0;
    for (std::size_t k = 0; k < dom.keep_outs.size() && k < 64; ++k)
      if ((near_keep_outs >> k & 1) &&
          c.radius - centre_separation(dom.keep_outs[k], frames.keep_outs[d][k], c.w) > -skin)
        keep_outs |= std::uint64_t{1} << k;
    if (sides || keep_outs || many_keep_outs)
      out.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(a), sides, keep_outs});
  }
}

// The circles either list names, once each, ascending.
void name_listed_circles(std::size_t circles, ContactList& list) {
  auto& named = list.named;
  named.assign(circles, 0);
  for (const auto& c : list.pairs) named[c.a] = named[c.b] = 1;
  for (const auto& c : list.boundary) named[c.circle] = 1;
  list.circles.clear();
  for (std::size_t k = 0; k < named.size(); ++k)
    if (named[k]) list.circles.push_back(static_cast<std::uint32_t>(k));
}

}  // namespace

void build_boundary_list(const LayoutSpec& spec, const DomainFrames& frames, const CircleScene& scene,
                         const Pose& q, const std::vector<double>& bound_radius,
                         const std::vector<Eigen::Vector2d>& half_extent, double skin, ContactList& list) {
  list.boundary.clear();
  for (std::size_t i = 0; i < spec.components.size(); ++i)
    append_part_boundary(spec, frames, scene, q, bound_radius, half_extent, skin, i, list.boundary);
  name_listed_circles(scene.circles.size(), list);
}

void update_boundary_list(const LayoutSpec& spec, const DomainFrames& frames, const CircleScene& scene,
                          const Pose& q, const std::vector<double>& bound_radius,
                          const std::vector<Eigen::Vector2d>& half_extent, const std::vector<unsigned char>& drifted,
                          ContactList& list) {
  auto& fresh = list.fresh_boundary;
  fresh.clear();
  for (std::size_t i = 0; i < drifted.size(); ++i)
    if (drifted[i]) append_part_boundary(spec, frames, scene, q, bound_radius, half_extent, list.skin, i, fresh);
  // Kept entries are those of parts not drifted: merged by part, in (part, circle) order.
  merge_updated_entries(
      list.boundary, fresh, list.merged_boundary, [&](const BoundaryContact& c) { return drifted[c.part] != 0; },
      [](const BoundaryContact& x, const BoundaryContact& y) { return x.part < y.part; });
  name_listed_circles(scene.circles.size(), list);
}

void add_domain_term_listed(const LayoutSpec& spec, const DomainFrames& frames, const CircleScene& scene,
                            const ContactList& list, double L, ExteriorPenalty& penalty, Pose& grad) {
  for (const BoundaryContact& e : list.boundary) {
    const std::size_t i = e.part, d = spec.components[i].domain;
    const Domain& dom = spec.domains[d];
    const WorldCircle& c = scene.circles[e.circle];
    if (e.sides) add_outline(dom.outline, frames.outline[d], e.sides, i, c, L, penalty, grad);
    for (std::size_t k = 0; k < dom.keep_outs.size(); ++k)
      if (k >= 64 || (e.keep_outs >> k & 1))
        add_keep_out(dom.keep_outs[k], frames.keep_outs[d][k], true, i, c, L, penalty, grad);
  }
}

void add_domain_term_reference(const LayoutSpec& spec, const CircleScene& scene, double L, ExteriorPenalty& penalty,
                               Pose& grad) {
  const std::size_t n = spec.components.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Domain& dom = spec.domains[spec.components[i].domain];
    for (std::size_t a = scene.first[i]; a < scene.first[i + 1]; ++a) {
      add_outline(dom.outline, footprint_rotation(dom.outline), kAllSides, i, scene.circles[a], L, penalty, grad);
      for (const auto& ko : dom.keep_outs)
        add_keep_out(ko, footprint_rotation(ko), false, i, scene.circles[a], L, penalty, grad);
    }
  }
}

}  // namespace satlayout::layout
