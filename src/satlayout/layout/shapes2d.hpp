#pragma once
// Footprints on a floor face (SPEC §3.3): parts are rectangles rotated about
// the face normal, or circles; a design domain is a rectangle or a circle
// with keep-outs (the central-cylinder hole, brackets). All in metres, in the
// body X-Y plane of the face.

#include <Eigen/Dense>

#include <string>
#include <variant>
#include <vector>

namespace satlayout::layout {

struct Circle {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  //!< [m]
  double radius = 0;                                 //!< [m]
};

// A rectangle of half-sizes (half_size.x along its own x, half_size.y along
// its own y) turned by `angle` [rad] about Z.
struct Rect {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();     //!< [m]
  Eigen::Vector2d half_size = Eigen::Vector2d::Zero();  //!< [m]
  double angle = 0;                                     //!< [rad]
};

using Footprint = std::variant<Rect, Circle>;

struct Domain {
  std::string face;                 // name of the face, e.g. "floor2-top"
  Footprint outline = Circle{};     // parts must lie inside it
  std::vector<Footprint> keep_outs; // parts must lie outside each
  double z_B = 0;                   //!< [m] height of the mounting surface
  int normal_sign = +1;             // +1: parts stand above z_B, -1: hang below it
};

}  // namespace satlayout::layout
