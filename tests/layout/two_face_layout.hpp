#pragma once
// The two-face layout the smooth-model tests share (layout_problem_test,
// penalty_terms_test): a rotated rectangle with two keep-outs above, a disc
// below, three parts on top and two below, every rotation kind; each test
// appends its own fixed parts, constraints and objective.

#include "satlayout/layout/layout_problem.hpp"

namespace satlayout::layout_testing {

inline constexpr const char* kTwoFaceDomainsAndParts = R"(
domains:
  - {face: top, z: 0.1, side: above, outline: {shape: rectangle, size: [1.0, 0.8], center: [0.05, 0], rotation_deg: 10},
     keep_outs: [{shape: circle, radius: 0.1, center: [0, 0]}, {shape: rectangle, size: [0.2, 0.1], center: [0.3, 0.25], rotation_deg: 20}]}
  - {face: bottom, z: -0.1, side: below, outline: {shape: circle, radius: 0.5}}
components:
  - {name: A, shape: box, size: [0.3, 0.12, 0.2], mass: 10, face: top, rotation: free}
  - {name: B, shape: box, size: [0.25, 0.2, 0.1], mass: 6, face: top, rotation: free}
  - {name: C, shape: cylinder, radius: 0.08, height: 0.3, mass: 4, face: top}
  - {name: D, shape: box, size: [0.2, 0.1, 0.15], mass: 3, face: bottom, rotation: free}
  - {name: E, shape: cylinder, radius: 0.1, height: 0.2, mass: 5, face: bottom}
)";

// A, B, C overlap each other, A sticks out of the outline and into both
// keep-outs, D overlaps E and leaves the circle.
inline const layout::Pose kCrowdedPose = {0.02, 0.05, 0.3,  0.25, 0.1, -0.4,  0.3, 0.2, 0.0,
                                          0.35, 0.1,  0.7,  0.2,  0.05, 0.0};
// The parts spread out: the pose at which the pair-distance, near-wall and
// other constraint terms are tested.
inline const layout::Pose kSpreadPose = {-0.3, -0.2, 0.3, 0.2, -0.2, 1.0, -0.35, 0.25, 0,
                                         0.2,  0.2,  0.4, -0.25, -0.2, 0};

}  // namespace satlayout::layout_testing
