#pragma once
// Exact 2-D geometry for verifying a layout (not the finite circles the
// optimiser uses): rotated rectangles and circles. Definitions, signs and
// tolerances: docs/layout-geometry.md.
//
// Every function takes closed sets (a part touching another or the outline
// is feasible) and returns a length in metres. The results are continuous in
// the inputs and pass through 0 exactly at contact, so a tangent
// configuration gives |value| of the order of 1e-16 times the size of the
// scene, never a spurious overlap. Negative radii or half-sizes, or
// non-finite values, throw std::invalid_argument (a programming error: the
// input readers reject them first).

#include "satlayout/layout/shapes2d.hpp"

#include <array>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace satlayout::layout {

// Signed separation of two footprints: > 0 the gap (shortest distance
// between them), < 0 minus the penetration depth (the length of the shortest
// translation that separates them), 0 when they touch.
double signed_separation(const Footprint& a, const Footprint& b);

// How well `part` lies inside `outline`: >= 0 the clearance (shortest
// distance from the part to the outline's boundary), < 0 minus the largest
// distance by which any point of the part lies outside the outline.
double containment_margin(const Footprint& part, const Footprint& outline);

// Corners of a rectangle, counter-clockwise.
std::array<Eigen::Vector2d, 4> corners(const Rect& r);

// Axis-aligned bounding box of a footprint: (min, max).
std::pair<Eigen::Vector2d, Eigen::Vector2d> bounding_box(const Footprint& f);

// --- Additions for the layout checker -------------------------------------

// min over the keep-outs of signed_separation(part, keep_out): >= 0 the part
// is clear of every keep-out; +infinity when the domain has none.
double keep_out_margin(const Footprint& part, const Domain& domain);

// min(containment_margin(part, domain.outline), keep_out_margin(part, domain)):
// >= 0 the part is placeable on this face, < 0 by how much it is not.
double domain_margin(const Footprint& part, const Domain& domain);

// Signed distance of a footprint from a straight line (a wall seen in plan):
// min over the points x of the footprint of (x - point)·n, with n = normal
// normalised (normal must be non-zero). > 0: the whole part is on the side
// `normal` points to, that far from the line; < 0: it crosses the line by
// that much. For "part within d of the +X wall at x = w" use point (w, 0),
// normal (-1, 0) and require 0 <= distance_to_line <= d.
double distance_to_line(const Footprint& f, const Eigen::Vector2d& point, const Eigen::Vector2d& normal);

// Exact check of a whole face: every part against the domain and every pair.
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

LayoutCheck check_layout(const Domain& domain, const std::vector<Footprint>& parts);

}  // namespace satlayout::layout
