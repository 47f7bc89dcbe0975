#include "satlayout/layout/exact_geometry.hpp"

#include <gtest/gtest.h>

// Boost 1.74's geometry still includes headers it has itself deprecated.
#define BOOST_ALLOW_DEPRECATED_HEADERS
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <stdexcept>
#include <vector>

#include "satlayout/core/rng.hpp"

using namespace satlayout;
using namespace satlayout::layout;
using Eigen::Vector2d;

namespace {

// The whole-face check the verifier makes, as a test helper: every part
// against the domain and every pair (the library's verifier builds its own
// constraint list from the same two functions).
struct PairSeparation {
  std::size_t i = 0, j = 0;  // indices into the parts, i < j
  double separation = 0;     //!< [m] signed_separation(parts[i], parts[j])
};

struct LayoutCheck {
  std::vector<double> domain_margin;  //!< [m] per part, domain_margin(part, domain)
  std::vector<PairSeparation> pairs;  // every pair i < j, ordered by (i, j)
  double worst_domain_margin = std::numeric_limits<double>::infinity();  //!< [m] min over the parts
  double worst_separation = std::numeric_limits<double>::infinity();     //!< [m] min over the pairs

  // True when no part leaves the domain or enters a keep-out by more than
  // `tolerance` [m] and no pair overlaps deeper than it (Teng: 1 µm).
  bool feasible(double tolerance) const {
    return worst_domain_margin >= -tolerance && worst_separation >= -tolerance;
  }
};

LayoutCheck check_layout(const Domain& domain, const std::vector<Footprint>& parts) {
  LayoutCheck out;
  out.domain_margin.reserve(parts.size());
  for (const Footprint& p : parts) {
    out.domain_margin.push_back(domain_margin(p, domain));
    out.worst_domain_margin = std::min(out.worst_domain_margin, out.domain_margin.back());
  }
  if (parts.size() > 1) out.pairs.reserve(parts.size() * (parts.size() - 1) / 2);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    for (std::size_t j = i + 1; j < parts.size(); ++j) {
      out.pairs.push_back({i, j, signed_separation(parts[i], parts[j])});
      out.worst_separation = std::min(out.worst_separation, out.pairs.back().separation);
    }
  }
  return out;
}



constexpr double kEps = std::numeric_limits<double>::epsilon();
const double kSqrt2 = std::numbers::sqrt2;

Rect rect(double x, double y, double hx, double hy, double angle = 0) { return Rect{{x, y}, {hx, hy}, angle}; }
Circle circle(double x, double y, double r) { return Circle{{x, y}, r}; }

// Rotates and translates a footprint as part of a rigid motion of the scene.
Footprint moved(const Footprint& f, double angle, const Vector2d& shift) {
  const Eigen::Rotation2Dd rot(angle);
  if (const auto* c = std::get_if<Circle>(&f)) return Circle{rot * c->center + shift, c->radius};
  const auto& r = std::get<Rect>(f);
  return Rect{rot * r.center + shift, r.half_size, r.angle + angle};
}

// ---------------------------------------------------------------------------
// Hand cases: touching
// ---------------------------------------------------------------------------

TEST(SignedSeparation, RectsTouchingEdgeToEdge) {
  // Decimal sizes (not exact in binary) so rounding is exercised.
  EXPECT_NEAR(signed_separation(rect(0, 0, 0.3, 0.2), rect(0.7, 0.1, 0.4, 0.25)), 0.0, 4 * kEps);
  EXPECT_NEAR(signed_separation(rect(0.1, 0.2, 0.3, 0.2), rect(0.1, -0.35, 0.05, 0.35)), 0.0, 4 * kEps);
}

TEST(SignedSeparation, RectCornerTouchingEdge) {
  // A square turned 45° whose left corner sits on the right edge of A.
  const double h = 0.2;
  const Rect a = rect(0, 0, 0.5, 0.3);
  const Rect b = rect(0.5 + h * kSqrt2, 0.1, h, h, std::numbers::pi / 4);
  EXPECT_NEAR(signed_separation(a, b), 0.0, 4 * kEps);
  // Pushed 1 mm in: depth 1 mm; pulled 1 mm out: gap 1 mm (to the corner).
  EXPECT_NEAR(signed_separation(a, rect(0.5 + h * kSqrt2 - 1e-3, 0.1, h, h, std::numbers::pi / 4)), -1e-3, 1e-15);
  EXPECT_NEAR(signed_separation(a, rect(0.5 + h * kSqrt2 + 1e-3, 0.1, h, h, std::numbers::pi / 4)), 1e-3, 1e-15);
}

TEST(SignedSeparation, RectsBothTurned45TouchingEdgeToEdge) {
  const double t = std::numbers::pi / 4;
  const Vector2d u(std::cos(t), std::sin(t)), v(-std::sin(t), std::cos(t));
  const Rect a = rect(0.1, -0.2, 0.3, 0.1, t);
  const Vector2d cb = a.center + (0.3 + 0.25) * u + 0.05 * v;  // side by side along A's own x
  EXPECT_NEAR(signed_separation(a, rect(cb.x(), cb.y(), 0.25, 0.2, t)), 0.0, 8 * kEps);
  const Vector2d cc = a.center + (0.1 + 0.2) * v - 0.1 * u;  // stacked along A's own y
  EXPECT_NEAR(signed_separation(a, rect(cc.x(), cc.y(), 0.15, 0.2, t)), 0.0, 8 * kEps);
}

TEST(SignedSeparation, CircleTangentToRectEdgeAndCorner) {
  const Rect a = rect(0.2, 0.1, 0.3, 0.2, 0.3);
  const auto k = corners(a);
  // Tangent to the edge k0-k1 at a point a third of the way along it.
  const Vector2d edge = (k[1] - k[0]).normalized();
  const Vector2d outward(edge.y(), -edge.x());  // counter-clockwise corners: outward is to the right
  const Vector2d foot = k[0] + (k[1] - k[0]) / 3;
  const double r = 0.07;
  EXPECT_NEAR(signed_separation(a, Circle{foot + r * outward, r}), 0.0, 4 * kEps);
  // Tangent to corner k2, centre on a ray inside that corner's outward quadrant.
  const Vector2d dir = (k[2] - a.center).normalized();
  EXPECT_NEAR(signed_separation(Circle{k[2] + r * dir, r}, a), 0.0, 4 * kEps);
}

TEST(SignedSeparation, CirclesTangent) {
  EXPECT_NEAR(signed_separation(circle(0.1, 0.2, 0.3), circle(0.1 + 0.5 * 0.6, 0.2 + 0.5 * 0.8, 0.2)), 0.0, 4 * kEps);
}

// ---------------------------------------------------------------------------
// Hand cases: gaps and depths
// ---------------------------------------------------------------------------

TEST(SignedSeparation, CornerToCornerGapIsEuclideanNotTheAxisGap) {
  // Nearest points are the corners (1, 1) and (2, 3): gap √5, while the best
  // separating axis alone would say 2.
  EXPECT_NEAR(signed_separation(rect(0, 0, 1, 1), rect(3, 4, 1, 1)), std::sqrt(5.0), 1e-15);
  // Circle off a corner: distance from the corner minus r.
  EXPECT_NEAR(signed_separation(rect(0, 0, 1, 1), circle(4, 5, 1)), 5.0 - 1.0, 1e-15);
}

TEST(SignedSeparation, NestedRectDepthIsTheShortestWayOut) {
  // Ways out: +x 0.7, -x 3.7, +y 0.8, -y 1.4.
  const Rect big = rect(0, 0, 2, 1), small = rect(1.5, 0.3, 0.2, 0.1);
  EXPECT_NEAR(signed_separation(big, small), -0.7, 1e-15);
  EXPECT_NEAR(signed_separation(small, big), -0.7, 1e-15);
}

TEST(SignedSeparation, RotatedOverlapsWithHandDepth) {
  // B (unit half-size, 45°) pokes its left corner into A's right edge:
  // depth 1 + √2 − 2.2 along x.
  EXPECT_NEAR(signed_separation(rect(0, 0, 1, 1), rect(2.2, 0, 1, 1, std::numbers::pi / 4)), -(1 + kSqrt2 - 2.2),
              1e-15);
  // A's corner (1, 1) pokes into the edge of a small diamond: the shortest
  // way out is along the diamond's edge normal (1, 1)/√2: depth 0.5 − 0.3√2.
  EXPECT_NEAR(signed_separation(rect(0, 0, 1, 1), rect(1.3, 1.3, 0.5, 0.5, std::numbers::pi / 4)),
              -(0.5 - 0.3 * kSqrt2), 1e-15);
}

TEST(SignedSeparation, CircleInsideRectDepth) {
  // Centre 0.1 from the top side, r = 0.05: out through the top, 0.15.
  EXPECT_NEAR(signed_separation(rect(0, 0, 1, 0.5), circle(0.3, 0.4, 0.05)), -0.15, 1e-15);
  // Centre outside, within r of the side: depth r − distance.
  EXPECT_NEAR(signed_separation(circle(1.02, 0, 0.05), rect(0, 0, 1, 0.5)), -0.03, 1e-15);
}

TEST(SignedSeparation, CirclesOverlapAndGap) {
  EXPECT_NEAR(signed_separation(circle(0, 0, 0.2), circle(0.3, 0, 0.15)), -0.05, 1e-15);
  EXPECT_NEAR(signed_separation(circle(0, 0, 0.2), circle(0.3, 0.4, 0.15)), 0.15, 1e-15);
  EXPECT_NEAR(signed_separation(circle(0, 0, 0.2), circle(0, 0, 0.1)), -0.3, 1e-15);  // concentric
}

TEST(SignedSeparation, RejectsNegativeSizes) {
  EXPECT_THROW(signed_separation(circle(0, 0, -1), circle(0, 0, 1)), std::invalid_argument);
  EXPECT_THROW(signed_separation(rect(0, 0, 1, -1), circle(0, 0, 1)), std::invalid_argument);
  EXPECT_THROW(containment_margin(rect(0, 0, 1, 1), circle(0, 0, std::nan(""))), std::invalid_argument);
}

// ---------------------------------------------------------------------------
// Containment
// ---------------------------------------------------------------------------

TEST(ContainmentMargin, RectInCircleWithCornerOnTheCircle) {
  // 0.3 x 0.4 half-sizes: corners at 0.5 from the centre, for any angle.
  for (double angle : {0.0, 0.4, 1.0, 2.5}) {
    EXPECT_NEAR(containment_margin(rect(0.1, -0.2, 0.3, 0.4, angle), circle(0.1, -0.2, 0.5)), 0.0, 4 * kEps);
  }
}

TEST(ContainmentMargin, RectStickingOutOfCircle) {
  // Shifted 0.1 along x: corner (0.4, ±0.4) lies √0.32 from the centre.
  EXPECT_NEAR(containment_margin(rect(0.1, 0, 0.3, 0.4), circle(0, 0, 0.5)), 0.5 - std::sqrt(0.32), 1e-15);
  // Well inside: clearance = R − farthest corner.
  EXPECT_NEAR(containment_margin(rect(0, 0, 0.03, 0.04), circle(0, 0, 0.5)), 0.45, 1e-15);
}

TEST(ContainmentMargin, CircleInCircle) {
  EXPECT_NEAR(containment_margin(circle(0.1, 0, 0.2), circle(0, 0, 0.5)), 0.2, 1e-15);
  EXPECT_NEAR(containment_margin(circle(0.4, 0, 0.2), circle(0, 0, 0.5)), -0.1, 1e-15);
}

TEST(ContainmentMargin, RectInTurnedRect) {
  // An outline of half-sizes (2, 1) turned 90°: it spans x in [-1, 1],
  // y in [-2, 2]. The part touches the right side.
  const Rect outline = rect(0, 0, 2, 1, std::numbers::pi / 2);
  EXPECT_NEAR(containment_margin(rect(0.5, 1.2, 0.5, 0.5), outline), 0.0, 4 * kEps);
  EXPECT_NEAR(containment_margin(rect(0.2, 1.0, 0.5, 0.5), outline), 0.3, 1e-15);
  // Sticking out of the top by 0.25 (side region): margin −0.25.
  EXPECT_NEAR(containment_margin(rect(0.0, 1.75, 0.5, 0.5), outline), -0.25, 1e-15);
  // A diamond poking its corner out of the right side by √2·0.5 − 0.4.
  EXPECT_NEAR(containment_margin(rect(0.6, 0, 0.5, 0.5, std::numbers::pi / 4), outline), -(0.5 * kSqrt2 - 0.4),
              1e-15);
}

TEST(ContainmentMargin, CircleOffTheCornerOfARectOutline) {
  // Centre (1.1, 1.1) outside the unit square's corner: the farthest point
  // is r beyond the centre along the corner diagonal, 0.1√2 + 0.2 out — not
  // the axis extent 0.3.
  EXPECT_NEAR(containment_margin(circle(1.1, 1.1, 0.2), rect(0, 0, 1, 1)), -(0.1 * kSqrt2 + 0.2), 1e-15);
  // Centre inside near the corner: the worst excess is along an axis.
  EXPECT_NEAR(containment_margin(circle(0.9, 0.95, 0.2), rect(0, 0, 1, 1)), -0.15, 1e-15);
  EXPECT_NEAR(containment_margin(circle(0.5, 0.0, 0.2), rect(0, 0, 1, 1)), 0.3, 1e-15);
}

TEST(DomainMargin, KeepOutsAndOutline) {
  Domain d;
  d.outline = rect(0, 0, 0.85, 0.7);
  d.keep_outs = {circle(0, 0, 0.3)};  // the central cylinder
  EXPECT_EQ(keep_out_margin(rect(0, 0, 0.1, 0.1), Domain{}), std::numeric_limits<double>::infinity());
  EXPECT_NEAR(keep_out_margin(rect(0.5, 0, 0.1, 0.1), d), 0.1, 1e-15);
  EXPECT_NEAR(domain_margin(rect(0.5, 0, 0.1, 0.1), d), 0.1, 1e-15);       // keep-out is nearer
  EXPECT_NEAR(domain_margin(rect(0.7, 0.4, 0.1, 0.1), d), 0.05, 1e-15);    // outline is nearer
  EXPECT_NEAR(domain_margin(rect(0.35, 0, 0.1, 0.1), d), -0.05, 1e-15);    // enters the cylinder
  EXPECT_NEAR(domain_margin(rect(0.8, 0.4, 0.1, 0.1), d), -0.05, 1e-15);   // leaves the floor
}

TEST(Corners, CounterClockwiseAndBoundingBox) {
  const Rect r = rect(1, 2, 0.3, 0.1, 0.5);
  const auto k = corners(r);
  double area2 = 0;  // shoelace: positive for counter-clockwise
  for (int i = 0; i < 4; ++i) area2 += k[i].x() * k[(i + 1) % 4].y() - k[(i + 1) % 4].x() * k[i].y();
  EXPECT_NEAR(area2 / 2, 4 * 0.3 * 0.1, 1e-14);
  const auto [lo, hi] = bounding_box(r);
  Vector2d klo = k[0], khi = k[0];
  for (const auto& p : k) {
    klo = klo.cwiseMin(p);
    khi = khi.cwiseMax(p);
  }
  EXPECT_LT((lo - klo).norm(), 1e-15);
  EXPECT_LT((hi - khi).norm(), 1e-15);
  const auto [clo, chi] = bounding_box(circle(1, 2, 0.5));
  EXPECT_EQ(clo, Vector2d(0.5, 1.5));
  EXPECT_EQ(chi, Vector2d(1.5, 2.5));
}

// ---------------------------------------------------------------------------
// Teng's perfect packing (SPEC §3.4)
// ---------------------------------------------------------------------------

// Four large circles r_L = (√2−1)R on the diagonals at R − r_L from the
// centre (so the neighbours touch: their centres are 2 r_L apart), one small
// r_S = (3−2√2)R at the centre, four small on the axes at R − r_S. All in
// metres, the whole packing turned by `turn`.
std::vector<Footprint> teng_packing(double R, double turn) {
  const double rl = (kSqrt2 - 1) * R, rs = (3 - 2 * kSqrt2) * R;
  std::vector<Footprint> out;
  for (int k = 0; k < 4; ++k) {
    const double t = turn + std::numbers::pi / 4 + k * std::numbers::pi / 2;
    out.push_back(Circle{(R - rl) * Vector2d(std::cos(t), std::sin(t)), rl});
  }
  out.push_back(Circle{Vector2d::Zero(), rs});
  for (int k = 0; k < 4; ++k) {
    const double t = turn + k * std::numbers::pi / 2;
    out.push_back(Circle{(R - rs) * Vector2d(std::cos(t), std::sin(t)), rs});
  }
  return out;
}

TEST(TengPacking, EveryContactIsExactAndNothingOverlaps) {
  const double R = 0.5;
  Domain d;
  d.outline = Circle{Vector2d::Zero(), R};
  for (double turn : {0.0, 0.37, 1.0}) {
    const auto parts = teng_packing(R, turn);
    const LayoutCheck check = check_layout(d, parts);
    ASSERT_EQ(check.pairs.size(), 36u);
    EXPECT_TRUE(check.feasible(1e-12));
    EXPECT_GE(check.worst_separation, -1e-12);
    EXPECT_GE(check.worst_domain_margin, -1e-12);
    // Contacts: large–large neighbours (4), large–centre (4), each wall
    // small with its two large (8); everything but the centre circle touches
    // the container (8).
    int tangent = 0;
    for (const auto& p : check.pairs) {
      const bool large_i = p.i < 4, large_j = p.j < 4;
      bool touching = false;
      if (large_i && large_j) touching = (p.j - p.i) % 2 == 1;               // neighbours, not diagonal
      if (large_i && p.j == 4) touching = true;                              // centre small
      if (large_i && p.j > 4) touching = (p.j - 5 == p.i) || ((p.j - 5) == (p.i + 1) % 4);  // flanking wall smalls
      if (touching) {
        ++tangent;
        EXPECT_NEAR(p.separation, 0.0, 4 * kEps * R) << p.i << "-" << p.j << " turn " << turn;
      } else {
        EXPECT_GT(p.separation, 0.01) << p.i << "-" << p.j;
      }
    }
    EXPECT_EQ(tangent, 16);
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if (i == 4) {
        EXPECT_NEAR(check.domain_margin[i], R - (3 - 2 * kSqrt2) * R, 1e-15);
      } else {
        EXPECT_NEAR(check.domain_margin[i], 0.0, 4 * kEps * R) << i;
      }
    }
  }
}

TEST(TengPacking, GrowingOneCircleByAMicrometreIsCaught) {
  const double R = 0.5;
  Domain d;
  d.outline = Circle{Vector2d::Zero(), R};
  auto parts = teng_packing(R, 0.2);
  std::get<Circle>(parts[0]).radius += 1e-6;
  const LayoutCheck check = check_layout(d, parts);
  EXPECT_NEAR(check.worst_separation, -1e-6, 1e-15);
  EXPECT_NEAR(check.worst_domain_margin, -1e-6, 1e-15);
  EXPECT_FALSE(check.feasible(0.5e-6));
  EXPECT_TRUE(check.feasible(1e-6 + 1e-12));
}

// ---------------------------------------------------------------------------
// Invariances
// ---------------------------------------------------------------------------

Footprint random_footprint(Rng& rng) {
  const Vector2d c(uniform(rng, -1, 1), uniform(rng, -1, 1));
  if (uniform01(rng) < 0.35) return Circle{c, uniform(rng, 0.02, 0.6)};
  return Rect{c, {uniform(rng, 0.005, 0.6), uniform(rng, 0.02, 0.6)}, uniform(rng, -4, 4)};
}

TEST(Invariance, SymmetryRigidMotionAndEquivalentDescriptions) {
  Rng rng(20240601);
  for (int n = 0; n < 3000; ++n) {
    const Footprint a = random_footprint(rng), b = random_footprint(rng);
    const double s = signed_separation(a, b);
    EXPECT_NEAR(signed_separation(b, a), s, 1e-14);
    const double turn = uniform(rng, -3, 3);
    const Vector2d shift(uniform(rng, -2, 2), uniform(rng, -2, 2));
    EXPECT_NEAR(signed_separation(moved(a, turn, shift), moved(b, turn, shift)), s, 1e-13);
    // A rectangle turned by 90° with swapped half-sizes is the same set.
    if (const auto* r = std::get_if<Rect>(&a)) {
      const Rect same{r->center, {r->half_size.y(), r->half_size.x()}, r->angle + std::numbers::pi / 2};
      EXPECT_NEAR(signed_separation(same, b), s, 1e-13);
      EXPECT_NEAR(containment_margin(same, b), containment_margin(a, b), 1e-13);
    }
    // A point is both a zero-radius circle and a zero-size rectangle.
    const Vector2d p(uniform(rng, -1, 1), uniform(rng, -1, 1));
    EXPECT_NEAR(signed_separation(Circle{p, 0}, b), signed_separation(Rect{p, {0, 0}, 0.3}, b), 1e-14);
  }
}

// ---------------------------------------------------------------------------
// Against an independent reference: Boost.Geometry on polygons
// ---------------------------------------------------------------------------

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint, false, true>;  // counter-clockwise, closed

constexpr int kCircleSides = 512;

// A polygon for the footprint. Rectangles are exact; a circle becomes an
// inscribed (inner) or circumscribed (outer) regular polygon, so that a
// property proved for both brackets the circle.
BPolygon polygon_of(const Footprint& f, bool outer) {
  BPolygon poly;
  if (const auto* r = std::get_if<Rect>(&f)) {
    for (const auto& k : corners(*r)) bg::append(poly.outer(), BPoint(k.x(), k.y()));
  } else {
    const auto& c = std::get<Circle>(f);
    const double rho = outer ? c.radius / std::cos(std::numbers::pi / kCircleSides) : c.radius;
    for (int i = 0; i < kCircleSides; ++i) {
      const double t = 2 * std::numbers::pi * i / kCircleSides;
      bg::append(poly.outer(), BPoint(c.center.x() + rho * std::cos(t), c.center.y() + rho * std::sin(t)));
    }
  }
  bg::correct(poly);
  return poly;
}

// How far a circle's inner and outer polygons are from the circle.
double polygon_error(const Footprint& f) {
  if (std::holds_alternative<Rect>(f)) return 0;
  return std::get<Circle>(f).radius * (1 / std::cos(std::numbers::pi / kCircleSides) - 1);
}

// Vertices of the same polygons, counter-clockwise, for the clipper below.
std::vector<Vector2d> vertices_of(const Footprint& f) {
  std::vector<Vector2d> v;
  if (const auto* r = std::get_if<Rect>(&f)) {
    for (const auto& k : corners(*r)) v.push_back(k);
  } else {
    const auto& c = std::get<Circle>(f);
    for (int i = 0; i < kCircleSides; ++i) {
      const double t = 2 * std::numbers::pi * i / kCircleSides;
      v.push_back(c.center + c.radius * Vector2d(std::cos(t), std::sin(t)));
    }
  }
  return v;
}

// Area of the intersection of two convex counter-clockwise polygons
// (Sutherland–Hodgman in plain doubles: Boost's set operations snap to an
// integer grid for robustness, which blurs contacts at 1e-7 of the scene).
double overlap_area(std::vector<Vector2d> a, const std::vector<Vector2d>& b, const Vector2d& shift_a) {
  for (auto& p : a) p += shift_a;
  const auto cross = [](const Vector2d& u, const Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
  for (std::size_t e = 0; e < b.size() && !a.empty(); ++e) {
    const Vector2d p0 = b[e], edge = b[(e + 1) % b.size()] - p0;
    const auto side = [&](const Vector2d& q) { return cross(edge, q - p0); };  // > 0 inside
    std::vector<Vector2d> out;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const Vector2d& cur = a[i];
      const Vector2d& nxt = a[(i + 1) % a.size()];
      const double sc = side(cur), sn = side(nxt);
      if (sc >= 0) out.push_back(cur);
      if ((sc >= 0) != (sn >= 0)) out.push_back(cur + (nxt - cur) * (sc / (sc - sn)));
    }
    a = std::move(out);
  }
  // Shoelace about the first vertex: near an exit through a corner the
  // overlap is a sliver of area ~δ², which sums about the origin would bury.
  double area2 = 0;
  for (std::size_t i = 1; i + 1 < a.size(); ++i) area2 += cross(a[i] - a[0], a[i + 1] - a[0]);
  return area2 / 2;
}

TEST(AgainstBoostGeometry, GapsAndOverlapsAgreeWithPolygonGeometry) {
  // Gap: for circles the inner/outer polygons bracket the true distance;
  // rectangles are exact polygons. Overlap: a negative separation beyond the
  // polygon error must show a positive intersection area of the inner
  // polygons, a positive one no contact of the outer polygons.
  Rng rng(7);
  int gaps = 0, overlaps = 0;
  for (int n = 0; n < 1200; ++n) {
    const Footprint a = random_footprint(rng), b = random_footprint(rng);
    if (std::holds_alternative<Circle>(a) && std::holds_alternative<Circle>(b)) continue;  // a formula, checked by hand
    const double s = signed_separation(a, b);
    const double err = polygon_error(a) + polygon_error(b) + 1e-9;
    const BPolygon ai = polygon_of(a, false), bi = polygon_of(b, false);
    const BPolygon ao = polygon_of(a, true), bo = polygon_of(b, true);
    if (s > err) {
      ++gaps;
      EXPECT_FALSE(bg::intersects(ao, bo)) << "n=" << n << " s=" << s;
      EXPECT_LE(bg::distance(ao, bo), s + 1e-12) << "n=" << n;
      EXPECT_GE(bg::distance(ai, bi), s - 1e-12) << "n=" << n;
    } else if (s < -err) {
      ++overlaps;
      EXPECT_GT(overlap_area(vertices_of(a), vertices_of(b), Vector2d::Zero()), 0.0) << "n=" << n << " s=" << s;
      EXPECT_TRUE(bg::intersects(ai, bi)) << "n=" << n;
    }
  }
  EXPECT_GT(gaps, 250);
  EXPECT_GT(overlaps, 250);
}

std::string describe(const Footprint& f) {
  std::ostringstream o;
  o.precision(17);
  if (const auto* r = std::get_if<Rect>(&f)) {
    o << "Rect{(" << r->center.x() << ", " << r->center.y() << "), (" << r->half_size.x() << ", " << r->half_size.y()
      << "), " << r->angle << "}";
  } else {
    const auto& c = std::get<Circle>(f);
    o << "Circle{(" << c.center.x() << ", " << c.center.y() << "), " << c.radius << "}";
  }
  return o.str();
}

// Penetration depth by its definition: the shortest translation of A after
// which A and B share no area, searched over directions (each by bisection
// on the distance travelled) on the inner polygons.
double brute_force_depth(const Footprint& a, const Footprint& b) {
  const std::vector<Vector2d> pa = vertices_of(a), pb = vertices_of(b);
  const auto exit_distance = [&](double theta) {
    const Vector2d dir(std::cos(theta), std::sin(theta));
    double lo = 0, hi = 5;  // overlapping at lo, apart at hi (shapes fit in a 3.4 m box)
    for (int it = 0; it < 38; ++it) {
      const double mid = 0.5 * (lo + hi);
      (overlap_area(pa, pb, mid * dir) > 0 ? lo : hi) = mid;
    }
    return hi;
  };
  // Coarse scan, then a golden-section search between the neighbours of
  // every coarse local minimum that could hold the global one (near its
  // minimum the exit distance is unimodal in the direction: depth/cos δ off
  // a flat side, smooth off a rounded one).
  const int coarse = 64;
  const double step = 2 * std::numbers::pi / coarse;
  std::vector<double> d(coarse);
  for (int k = 0; k < coarse; ++k) d[k] = exit_distance(k * step);
  const double coarse_best = *std::min_element(d.begin(), d.end());
  double best = coarse_best;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int k = 0; k < coarse; ++k) {
    const bool local_min = d[k] <= d[(k + 1) % coarse] && d[k] <= d[(k + coarse - 1) % coarse];
    if (!local_min || d[k] > 1.02 * coarse_best) continue;
    double a = (k - 1) * step, b = (k + 1) * step;
    double x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = exit_distance(x1), f2 = exit_distance(x2);
    for (int it = 0; it < 28; ++it) {
      if (f1 < f2) {
        b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = exit_distance(x1);
      } else {
        a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = exit_distance(x2);
      }
    }
    best = std::min({best, f1, f2});
  }
  return best;
}

TEST(AgainstBoostGeometry, PenetrationDepthIsTheShortestSeparatingTranslation) {
  // The direction is found to 2·5.6°·0.618^28 = 2e-7 rad, so the exit
  // distance along it is depth/cos δ within 1e-13 relative; what remains is
  // the circle polygon error and the bisection's 2e-11. Circle–circle pairs
  // are left out: their depth is a one-line formula checked by hand above,
  // and clipping two 512-gons is what would make this test slow.
  Rng rng(11);
  int checked = 0;
  while (checked < 8) {
    const Footprint a = random_footprint(rng), b = random_footprint(rng);
    const double s = signed_separation(a, b);
    if (s > -0.02 || (std::holds_alternative<Circle>(a) && std::holds_alternative<Circle>(b))) continue;
    ++checked;
    const double depth = brute_force_depth(a, b);
    EXPECT_NEAR(depth, -s, 1e-9 * depth + 2 * (polygon_error(a) + polygon_error(b)) + 1e-10) << "case " << checked << " " << describe(a) << " " << describe(b);
  }
}

// Containment by sampling the part's boundary (the worst point of a convex
// part inside or outside a convex outline lies on its boundary): the
// largest distance outside the outline polygon and, when all inside, the
// least distance to the outline's boundary.
double sampled_containment(const Footprint& part, const Footprint& outline) {
  std::vector<Vector2d> pts;
  if (const auto* r = std::get_if<Rect>(&part)) {
    const auto k = corners(*r);
    for (int e = 0; e < 4; ++e) {
      for (int i = 0; i < 400; ++i) pts.push_back(k[e] + (k[(e + 1) % 4] - k[e]) * (i / 400.0));
    }
  } else {
    const auto& c = std::get<Circle>(part);
    for (int i = 0; i < 4096; ++i) {
      const double t = 2 * std::numbers::pi * i / 4096;
      pts.push_back(c.center + c.radius * Vector2d(std::cos(t), std::sin(t)));
    }
  }
  double worst_out = 0, least_clear = std::numeric_limits<double>::infinity();
  if (const auto* o = std::get_if<Circle>(&outline)) {
    for (const auto& p : pts) {
      const double d = (p - o->center).norm() - o->radius;
      worst_out = std::max(worst_out, d);
      least_clear = std::min(least_clear, -d);
    }
  } else {
    const BPolygon poly = polygon_of(outline, false);
    bg::model::linestring<BPoint> ring(poly.outer().begin(), poly.outer().end());
    for (const auto& p : pts) {
      const BPoint bp(p.x(), p.y());
      worst_out = std::max(worst_out, bg::distance(bp, poly));
      least_clear = std::min(least_clear, bg::distance(bp, ring));
    }
  }
  return worst_out > 0 ? -worst_out : least_clear;
}

TEST(AgainstSampling, ContainmentMarginMatchesBoundarySampling) {
  // Rect parts: corners are sampled exactly, so only rounding remains. A
  // circle part sampled at 4096 points misses its extreme by at most
  // r(1 − cos(π/4096)) < 3e-7 r.
  Rng rng(3);
  int inside = 0, outside = 0;
  for (int n = 0; n < 600; ++n) {
    const Footprint part = random_footprint(rng);
    const Footprint outline = (n % 2) ? Footprint{Circle{{uniform(rng, -0.3, 0.3), uniform(rng, -0.3, 0.3)},
                                                         uniform(rng, 0.5, 1.5)}}
                                      : Footprint{Rect{{uniform(rng, -0.3, 0.3), uniform(rng, -0.3, 0.3)},
                                                       {uniform(rng, 0.5, 1.5), uniform(rng, 0.5, 1.5)},
                                                       uniform(rng, -4, 4)}};
    const double m = containment_margin(part, outline);
    (m >= 0 ? inside : outside) += 1;
    EXPECT_NEAR(m, sampled_containment(part, outline), 3e-7 + 1e-12) << "n=" << n;
  }
  EXPECT_GT(inside, 100);
  EXPECT_GT(outside, 100);
}

}  // namespace
