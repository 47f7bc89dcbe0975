#pragma once
// Plan view of one layout face: the domain outline and keep-outs, each part
// with its label (fixed parts and violated ones styled apart), optionally the
// finite circles that cover each part, and the system CoM.

#include "satlayout/layout/shapes2d.hpp"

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

std::string layout_plan_svg(const FacePlan& plan, bool show_circles);

}  // namespace satlayout
