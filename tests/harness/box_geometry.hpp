#pragma once
// A bus section for the harness tests: two floors 2 m apart (z = 0 and
// z = 2, 2 m x 2 m, centred on the Z axis), the +X and +Y walls between
// them, the edges they share, and an opening through the central cylinder
// from floor 1 at (0, 0, 0) to floor 2 at (0, 0, 2) with 0.1 m extra.

#include "satlayout/harness/harness_geometry.hpp"

namespace satlayout::harness::testing {

enum BoxFace { kFloor1 = 0, kFloor2 = 1, kWallX = 2, kWallY = 3 };

inline HarnessGeometry box_geometry(bool with_opening = true) {
  using V = Eigen::Vector3d;
  HarnessGeometry g;
  g.faces.push_back({"floor1", V(0, 0, 0), V::UnitX(), V::UnitY(), {2, 2}});
  g.faces.push_back({"floor2", V(0, 0, 2), V::UnitX(), V::UnitY(), {2, 2}});
  g.faces.push_back({"wall+X", V(1, 0, 1), V::UnitY(), V::UnitZ(), {2, 2}});
  g.faces.push_back({"wall+Y", V(0, 1, 1), -V::UnitX(), V::UnitZ(), {2, 2}});
  g.portals.push_back(shared_edge("floor1/wall+X", kFloor1, kWallX, V(1, -1, 0), V(1, 1, 0)));
  g.portals.push_back(shared_edge("wall+X/floor2", kWallX, kFloor2, V(1, -1, 2), V(1, 1, 2)));
  g.portals.push_back(shared_edge("floor1/wall+Y", kFloor1, kWallY, V(-1, 1, 0), V(1, 1, 0)));
  g.portals.push_back(shared_edge("wall+Y/floor2", kWallY, kFloor2, V(-1, 1, 2), V(1, 1, 2)));
  g.portals.push_back(shared_edge("corner", kWallX, kWallY, V(1, 1, 0), V(1, 1, 2)));
  if (with_opening) g.portals.push_back(opening("cylinder", kFloor1, V(0, 0, 0), V(0, 0, 0), kFloor2, V(0, 0, 2), V(0, 0, 2), 0.1));
  return g;
}

inline int portal_named(const HarnessGeometry& g, const std::string& name) {
  for (std::size_t i = 0; i < g.portals.size(); ++i)
    if (g.portals[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace satlayout::harness::testing
