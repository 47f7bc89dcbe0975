#pragma once
// Plan view of one layout face: the domain outline and keep-outs, each part
// with its label (fixed parts and violated ones styled apart), optionally the
// finite circles that cover each part, and the system CoM.
//
// Always seen from +Z (looking down -Z), +X right and +Y up, for the top and
// the bottom face alike, so the faces of one floor register with each other;
// mm tick labels, a scale bar and a legend. Each part is one group
// <g id="part-i"> (i = index into items) holding its shape, its label (fitted
// inside, along the longer side of a rectangle, or outside with a leader
// line when too small) and a <title> tooltip; the circles, when shown, are
// in <g id="finite-circles">, the CoM marker in <g id="com">. `violated` is
// the caller's verdict (from the exact verification, layout_verifier); the
// picture does not test geometry itself. See docs/layout-geometry.md.

#include "satlayout/layout/shapes2d.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace satlayout {

struct PlanItem {
  std::string label;
  layout::Footprint footprint;
  std::vector<layout::Circle> circles;  // finite-circle cover, drawn when asked
  bool fixed = false;
  bool violated = false;  // drawn in red: overlaps or leaves the domain
};

struct FacePlan {
  std::string title;
  layout::Domain domain;
  std::vector<PlanItem> items;
  std::optional<Eigen::Vector2d> com_xy;  //!< [m] system CoM projected on the face
};

// The whole SVG document. show_circles: draw each item's finite circles.
std::string layout_plan_svg(const FacePlan& plan, bool show_circles);

}  // namespace satlayout
