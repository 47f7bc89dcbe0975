#include "satlayout/layout/exact_geometry.hpp"

#include "satlayout/core/rotation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace satlayout::layout {
namespace {

using Eigen::Vector2d;

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("exact_geometry: ") + what);
}

void validate(const Rect& r) {
  require(r.center.allFinite() && std::isfinite(r.angle), "rectangle centre and angle must be finite");
  require(r.half_size.allFinite() && r.half_size.x() >= 0 && r.half_size.y() >= 0,
          "rectangle half-sizes must be finite and >= 0");
}
void validate(const Circle& c) {
  require(c.center.allFinite(), "circle centre must be finite");
  require(std::isfinite(c.radius) && c.radius >= 0, "circle radius must be finite and >= 0");
}
void validate(const Footprint& f) {
  std::visit([](const auto& s) { validate(s); }, f);
}

// The rectangle's own x and y axes in the face frame.
Vector2d axis_u(const Rect& r) { return {std::cos(r.angle), std::sin(r.angle)}; }
Vector2d axis_v(const Rect& r) { return {-std::sin(r.angle), std::cos(r.angle)}; }

// A point in the rectangle's own frame (centre at the origin, sides along x, y).
Vector2d to_local(const Rect& r, const Vector2d& p) {
  const Vector2d d = p - r.center;
  return {d.dot(axis_u(r)), d.dot(axis_v(r))};
}

// Half-width of the rectangle's projection on the unit vector n.
double projected_radius(const Rect& r, const Vector2d& n) {
  return r.half_size.x() * std::abs(axis_u(r).dot(n)) + r.half_size.y() * std::abs(axis_v(r).dot(n));
}

// Distance from the origin-centred box [-h, h] to a point q in its frame
// (0 inside).
double distance_outside_box(const Vector2d& h, const Vector2d& q) {
  const double dx = std::max(std::abs(q.x()) - h.x(), 0.0);
  const double dy = std::max(std::abs(q.y()) - h.y(), 0.0);
  return std::hypot(dx, dy);
}

double point_segment_distance(const Vector2d& p, const Vector2d& a, const Vector2d& b) {
  const Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double separation(const Circle& a, const Circle& b) {
  return (b.center - a.center).norm() - a.radius - b.radius;
}

double separation(const Rect& r, const Circle& c) { return separation(r, rotation_2d(r.angle), c); }

double separation(const Rect& a, const Rect& b) {
  // Separating-axis theorem over the four edge normals: for two convex
  // polygons the largest signed gap along these axes is exactly minus the
  // penetration depth when they intersect (the minimum translation is along
  // an edge normal of their Minkowski difference). When some axis separates
  // them that gap is only a lower bound of the distance (corner to corner),
  // so the distance is then computed exactly as the nearest corner-edge pair.
  const Vector2d d = b.center - a.center;
  double best = -std::numeric_limits<double>::infinity();
  for (const Vector2d& n : {axis_u(a), axis_v(a), axis_u(b), axis_v(b)}) {
    best = std::max(best, std::abs(d.dot(n)) - projected_radius(a, n) - projected_radius(b, n));
  }
  if (best <= 0) return best;
  const auto ca = corners(a), cb = corners(b);
  double dist = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    for (int k = 0; k < 4; ++k) {
      dist = std::min(dist, point_segment_distance(ca[i], cb[k], cb[(k + 1) % 4]));
      dist = std::min(dist, point_segment_distance(cb[i], ca[k], ca[(k + 1) % 4]));
    }
  }
  return dist;
}

double separation(const Circle& c, const Rect& r) { return separation(r, c); }

double containment(const Circle& part, const Circle& outline) {
  return outline.radius - ((part.center - outline.center).norm() + part.radius);
}

double containment(const Rect& part, const Circle& outline) {
  // The farthest point of a rectangle from any point is one of its corners.
  double far = 0;
  for (const Vector2d& k : corners(part)) far = std::max(far, (k - outline.center).norm());
  return outline.radius - far;
}

double containment(const Rect& part, const Rect& outline) {
  // In the outline's frame: the clearance is the least slack along its two
  // axes. Outside, the distance to a convex set is convex, so its maximum
  // over the part is at a corner.
  const Vector2d p = to_local(outline, part.center);
  const Vector2d ex(projected_radius(part, axis_u(outline)), projected_radius(part, axis_v(outline)));
  const double clearance = std::min(outline.half_size.x() - std::abs(p.x()) - ex.x(),
                                    outline.half_size.y() - std::abs(p.y()) - ex.y());
  if (clearance >= 0) return clearance;
  double worst = 0;
  for (const Vector2d& k : corners(part)) {
    worst = std::max(worst, distance_outside_box(outline.half_size, to_local(outline, k)));
  }
  return -worst;
}

double containment(const Circle& part, const Rect& outline) {
  // Clearance as for a rectangle part. Outside: with the centre outside the
  // outline the farthest point is r beyond the centre's own distance (it lies
  // on the ray from the nearest outline point through the centre, which for
  // a centre off a corner is not along an outline axis); with the centre
  // inside, the worst excess is along an axis, i.e. minus the clearance.
  const Vector2d p = to_local(outline, part.center);
  const Vector2d& h = outline.half_size;
  const double clearance = std::min(h.x() - std::abs(p.x()), h.y() - std::abs(p.y())) - part.radius;
  if (clearance >= 0) return clearance;
  if (std::abs(p.x()) > h.x() || std::abs(p.y()) > h.y()) return -(distance_outside_box(h, p) + part.radius);
  return clearance;
}

}  // namespace

double separation(const Rect& r, const Eigen::Matrix2d& R, const Circle& c) {
  // Work in the rectangle's frame. Outside it the gap (or depth, r minus the
  // distance) follows from the closest point; with the centre inside, the
  // shortest way out of the rectangle inflated by r is through the nearest
  // side: depth = distance to that side + r.
  const Vector2d d = c.center - r.center;
  const Vector2d p(d.dot(R.col(0)), d.dot(R.col(1)));  // to_local with the given axes
  const Vector2d& h = r.half_size;
  if (std::abs(p.x()) > h.x() || std::abs(p.y()) > h.y()) return distance_outside_box(h, p) - c.radius;
  return -(std::min(h.x() - std::abs(p.x()), h.y() - std::abs(p.y())) + c.radius);
}

std::array<Vector2d, 4> corners(const Rect& r) {
  const Vector2d u = axis_u(r) * r.half_size.x(), v = axis_v(r) * r.half_size.y();
  return {r.center - u - v, r.center + u - v, r.center + u + v, r.center - u + v};
}

std::pair<Vector2d, Vector2d> bounding_box(const Footprint& f) {
  validate(f);
  if (const auto* c = std::get_if<Circle>(&f)) {
    const Vector2d e = Vector2d::Constant(c->radius);
    return {c->center - e, c->center + e};
  }
  const auto& r = std::get<Rect>(f);
  const Vector2d e(projected_radius(r, Vector2d::UnitX()), projected_radius(r, Vector2d::UnitY()));
  return {r.center - e, r.center + e};
}

double signed_separation(const Footprint& a, const Footprint& b) {
  validate(a);
  validate(b);
  return std::visit([](const auto& x, const auto& y) { return separation(x, y); }, a, b);
}

double containment_margin(const Footprint& part, const Footprint& outline) {
  validate(part);
  validate(outline);
  return std::visit([](const auto& p, const auto& o) { return containment(p, o); }, part, outline);
}

double keep_out_margin(const Footprint& part, const Domain& domain) {
  double m = std::numeric_limits<double>::infinity();
  for (const Footprint& k : domain.keep_outs) m = std::min(m, signed_separation(part, k));
  return m;
}

double domain_margin(const Footprint& part, const Domain& domain) {
  return std::min(containment_margin(part, domain.outline), keep_out_margin(part, domain));
}

}  // namespace satlayout::layout
