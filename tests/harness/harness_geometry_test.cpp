#include "satlayout/harness/harness_geometry.hpp"

#include "satlayout/core/error.hpp"

#include <gtest/gtest.h>

#include "box_geometry.hpp"

using namespace satlayout;
using namespace satlayout::harness;
using namespace satlayout::harness::testing;

TEST(HarnessGeometry, FaceCoordinatesRoundTripAndHeightsAreAlongTheNormal) {
  const HarnessGeometry g = box_geometry();
  validate(g);
  const RoutingFace& wall = g.faces[kWallX];
  const Eigen::Vector3d p(0.9, 0.3, 1.4);
  EXPECT_TRUE(wall.local(p).isApprox(Eigen::Vector2d(0.3, 0.4)));
  EXPECT_NEAR(wall.height(p), -0.1, 1e-15);  // inside the bus: against the outward normal +X
  EXPECT_TRUE(wall.point(wall.local(p)).isApprox(Eigen::Vector3d(1, 0.3, 1.4)));
  const Portal& cyl = g.portals[portal_named(g, "cylinder")];
  EXPECT_NEAR(cyl.crossing_length(0.5), 2.1, 1e-15);
  EXPECT_NEAR(g.portals[0].crossing_length(0.3), 0, 1e-15);
  EXPECT_EQ(g.face_index("wall+Y"), kWallY);
  EXPECT_EQ(g.face_index("roof"), -1);
}

TEST(HarnessGeometry, ValidateListsEveryBrokenRule) {
  HarnessGeometry g = box_geometry();
  g.faces[kWallY].v_B = Eigen::Vector3d(0, 0.5, 1);  // not unit, not normal to u? (u = -x: normal)
  g.faces[kFloor2].size = {0, 2};
  g.faces.push_back(g.faces[kFloor1]);              // a second "floor1"
  g.portals[0].a1_B = Eigen::Vector3d(1, 1, 0.2);   // off floor 1
  g.portals.push_back(shared_edge("self", kFloor1, kFloor1, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()));
  try {
    validate(g);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const char* part : {"faces[3].v = [0, 0.5, 1]: must be a unit vector", "faces[1].size[0] = 0: must be positive (m)",
                             "faces[4].name = floor1: duplicate face name",
                             "portals[0].a1 = [1, 1, 0.2]: must lie on the face floor1 (within 1 um)",
                             "portals[6].faces = [0, 0]: must be two faces of [0, 5)"})
      EXPECT_NE(msg.find(part), std::string::npos) << part << "\n" << msg;
  }
}
