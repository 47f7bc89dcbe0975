#pragma once
// Exact 2-D geometry for verifying a layout (not the finite circles the
// optimiser uses): rotated rectangles and circles.

#include "satlayout/layout/shapes2d.hpp"

#include <array>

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

}  // namespace satlayout::layout
