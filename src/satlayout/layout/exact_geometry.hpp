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

// The same for a rectangle and a circle, with R = rotation_2d(r.angle) given
// by a caller that measures many circles against one rectangle (no
// validation: the caller's rectangle is valid).
double separation(const Rect& r, const Eigen::Matrix2d& R, const Circle& c);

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


}  // namespace satlayout::layout
