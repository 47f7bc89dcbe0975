// The penalised layout function: analytic gradients against central
// differences for every term, the circle overlap measure, the broad phase.
#include <gtest/gtest.h>

#include "satlayout/io/spec_node.hpp"
#include "satlayout/layout/layout_problem.hpp"
#include "satlayout/layout/layout_spec_reader.hpp"

#include <cmath>
#include <string>

using namespace satlayout;
using namespace satlayout::layout;

namespace {

LayoutSpec spec_from(const std::string& yaml) { return read_layout_spec(load_spec_text(yaml, "test.yaml")); }

// Max relative error of the analytic gradient over every pose entry.
void expect_gradient_matches(const LayoutProblem& p, const Pose& q, double r, double margin = 0) {
  Pose g;
  Evaluation e;
  p.evaluate(q, r, &g, &e, margin);
  ASSERT_GT(e.penalty_sum + e.objective, 0) << "the test point must make the terms non-zero";
  double scale = 0;
  for (double v : g) scale = std::max(scale, std::abs(v));
  ASSERT_GT(scale, 0);
  for (std::size_t k = 0; k < q.size(); ++k) {
    const double h = 1e-6;
    Pose a = q, b = q;
    a[k] += h;
    b[k] -= h;
    const double num = (p.evaluate(a, r, nullptr, nullptr, margin) - p.evaluate(b, r, nullptr, nullptr, margin)) / (2 * h);
    EXPECT_NEAR(g[k], num, 1e-6 * scale + 1e-6 * std::abs(num)) << "pose entry " << k;
  }
}

const char* kBoxes = R"(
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
fixed_parts:
  - {name: S, shape: box, size: [1, 1, 0.02], mass: 20, position: [0.01, -0.02, 0], rotation_deg: 5}
objective: {products: 1, moments: 0.3}
optimizer: {circle_accuracy: 0.01}
)";

// A pose where A, B, C overlap each other, A sticks out of the outline and
// into both keep-outs, D overlaps E and leaves the circle.
Pose crowded_pose() {
  return {0.02, 0.05, 0.3,  0.25, 0.1, -0.4,  0.3, 0.2, 0.0,  0.35, 0.1, 0.7,  0.2, 0.05, 0.0};
}

}  // namespace

TEST(LayoutProblem, GradientOfOverlapContainmentKeepOutsAndObjective) {
  const LayoutProblem p(spec_from(kBoxes));
  Evaluation e;
  p.evaluate(crowded_pose(), 1.0, nullptr, &e);
  EXPECT_GT(e.max_overlap, 0.01);
  expect_gradient_matches(p, crowded_pose(), 1.0);
  expect_gradient_matches(p, crowded_pose(), 1000.0);
}

TEST(LayoutProblem, GradientOfObjectiveAlone) {
  const LayoutProblem p(spec_from(kBoxes));
  // Spread out: no constraint active, only f (products and moments).
  const Pose q = {-0.3, -0.2, 0.3, 0.2, -0.2, 1.0, -0.35, 0.25, 0, 0.2, 0.2, 0.4, -0.25, -0.2, 0};
  // r = 0: the merit is f/I_ref alone.
  Evaluation e;
  const double phi = p.evaluate(q, 0.0, nullptr, &e);
  EXPECT_NEAR(phi, e.objective / p.inertia_scale(), 1e-5 * e.objective / p.inertia_scale());  // smooth |x| differs by <= 3 eta
  expect_gradient_matches(p, q, 0.0);
}

TEST(LayoutProblem, ObjectiveWeightScalesOnlyTheObjective) {
  // The repair phase of the optimiser evaluates the constraints alone
  // (objective_weight 0): merit and gradient are then r * Σ max(0, g)² and
  // its gradient; a weight w gives w f/I_ref + r Σ max(0, g)².
  const LayoutProblem p(spec_from(kBoxes));
  const Pose q = crowded_pose();
  const double r = 7.0;
  Evaluation full, none;
  Pose g_full, g_none, g_half;
  p.evaluate(q, r, &g_full, &full);
  p.evaluate(q, r, &g_none, &none, 0, 0.0);
  EXPECT_DOUBLE_EQ(none.merit, r * none.penalty_sum);
  EXPECT_DOUBLE_EQ(none.penalty_sum, full.penalty_sum);
  EXPECT_DOUBLE_EQ(none.objective, full.objective);  // still the exact f
  const double half = p.evaluate(q, r, &g_half, nullptr, 0, 0.5);
  EXPECT_NEAR(half, 0.5 * (full.merit + none.merit), 1e-12 * full.merit);
  double scale = 0;
  for (std::size_t k = 0; k < q.size(); ++k) scale = std::max(scale, std::abs(g_full[k]));
  bool objective_moves_gradient = false;
  for (std::size_t k = 0; k < q.size(); ++k) {
    EXPECT_NEAR(g_half[k], 0.5 * (g_full[k] + g_none[k]), 1e-12 * scale) << "pose entry " << k;
    objective_moves_gradient |= std::abs(g_full[k] - g_none[k]) > 1e-9 * scale;
  }
  EXPECT_TRUE(objective_moves_gradient);
  // Gradient of the constraints alone against central differences.
  for (std::size_t k = 0; k < q.size(); ++k) {
    const double h = 1e-6;
    Pose a = q, b = q;
    a[k] += h;
    b[k] -= h;
    const double num = (p.evaluate(a, r, nullptr, nullptr, 0, 0.0) - p.evaluate(b, r, nullptr, nullptr, 0, 0.0)) / (2 * h);
    EXPECT_NEAR(g_none[k], num, 1e-6 * scale + 1e-6 * std::abs(num)) << "pose entry " << k;
  }
}

TEST(LayoutProblem, GradientOfEveryOtherConstraint) {
  std::string yaml = kBoxes;
  yaml += R"(constraints:
  com: {expected: [0.1, -0.05], tolerance: [0.001, 0.002]}
  near: [{a: A, b: C, distance: 0.05}]
  far: [{a: A, b: B, distance: 0.6}, {a: D, b: E, distance: 0.5}]
  near_wall: [{part: A, wall: +x, distance: 0.01}, {part: B, wall: -y, distance: 0.02}, {part: D, wall: outline, distance: 0.01}]
  inertia_angle: {max: 0.001 rad}
)";
  const LayoutProblem p(spec_from(yaml));
  const Pose q = {-0.3, -0.2, 0.3, 0.2, -0.2, 1.0, -0.35, 0.25, 0, 0.2, 0.2, 0.4, -0.25, -0.2, 0};
  Evaluation e;
  p.evaluate(q, 10.0, nullptr, &e);
  EXPECT_GT(e.max_other, 0);
  expect_gradient_matches(p, q, 10.0);
  expect_gradient_matches(p, q, 10.0, 1e-3);  // with the polish margin
}

TEST(LayoutProblem, GradientOfStabilityRegions) {
  for (const char* region : {"A", "B"}) {
    std::string yaml = kBoxes;
    yaml += std::string("constraints:\n  stability: {region: ") + region + "}\n";
    const LayoutProblem p(spec_from(yaml));
    const Pose q = {-0.3, -0.2, 0.3, 0.2, -0.2, 1.0, -0.35, 0.25, 0, 0.2, 0.2, 0.4, -0.25, -0.2, 0};
    Evaluation e;
    p.evaluate(q, 10.0, nullptr, &e);
    EXPECT_GT(e.max_other, 0) << region;  // a flat plate layout is not passively stable
    expect_gradient_matches(p, q, 10.0);
  }
}

TEST(LayoutProblem, CircleOverlapIsZeroExactlyWhenCirclesSeparate) {
  const LayoutProblem p(spec_from(R"(
domains: [{face: f, z: 0, side: above, outline: {shape: circle, radius: 10}}]
components:
  - {name: A, shape: cylinder, radius: 0.3, height: 0.1, mass: 1, face: f}
  - {name: B, shape: cylinder, radius: 0.2, height: 0.1, mass: 1, face: f}
objective: moments
)"));
  for (double gap : {1e-3, 1e-9, 0.0, -1e-9, -1e-3}) {
    const Pose q = {0, 0, 0, 0.5 + gap, 0, 0};
    Evaluation e;
    p.evaluate(q, 1.0, nullptr, &e);
    if (gap >= 0) {
      EXPECT_EQ(e.penalty_sum, 0) << gap;
      EXPECT_EQ(e.max_overlap, 0) << gap;
    } else {
      EXPECT_GT(e.penalty_sum, 0) << gap;
      EXPECT_NEAR(e.max_overlap, -gap, 1e-15) << gap;
    }
  }
}

TEST(LayoutProblem, BroadPhaseKeepsEveryOverlappingPair) {
  // Many boxes at random: every pair whose circles overlap must be a
  // candidate, and far fewer pairs than n²/2 are tested when sparse.
  std::string yaml = "domains: [{face: f, z: 0, side: above, outline: {shape: rectangle, size: [20, 20]}}]\ncomponents:\n";
  const int n = 120;
  for (int i = 0; i < n; ++i)
    yaml += "  - {name: P" + std::to_string(i) + ", shape: box, size: [0.4, 0.3, 0.2], mass: 1, face: f, rotation: free}\n";
  yaml += "objective: moments\n";
  const LayoutProblem p(spec_from(yaml));
  Rng rng(7);
  const Pose q = p.random_pose(rng);
  std::vector<std::vector<Circle>> circles;
  for (int i = 0; i < n; ++i) circles.push_back(p.world_circles(i, q));
  std::size_t overlapping = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      bool hit = false;
      for (const auto& a : circles[i])
        for (const auto& b : circles[j]) hit = hit || (a.center - b.center).norm() < a.radius + b.radius;
      overlapping += hit;
    }
  ASSERT_GT(overlapping, 0u);
  // Brute force penalty over overlapping pairs equals the broad-phase one:
  // checked through the count of candidates being a superset.
  const std::size_t candidates = p.candidate_pairs(q);
  EXPECT_GE(candidates, overlapping);
  EXPECT_LT(candidates, static_cast<std::size_t>(n * (n - 1) / 2 / 10));
}

TEST(LayoutProblem, VariablesFollowFixedAndRotationModes) {
  const LayoutProblem p(spec_from(R"(
domains: [{face: f, z: 0, side: above, outline: {shape: rectangle, size: [2, 1]}}]
components:
  - {name: A, shape: box, size: [0.3, 0.2, 0.1], mass: 1, face: f, rotation: free}
  - {name: B, shape: box, size: [0.3, 0.2, 0.1], mass: 1, face: f, rotation: steps90}
  - {name: C, shape: box, size: [0.3, 0.2, 0.1], mass: 1, face: f, fixed: true, position: [0.5, 0.2]}
objective: moments
)"));
  EXPECT_EQ(p.dimension(), 3u + 2u);  // A: x, y, angle; B: x, y (its angle is discrete); C: none
  EXPECT_EQ(p.lower_bounds()[0], -1.0);
  EXPECT_EQ(p.upper_bounds()[1], 0.5);
  Rng rng(3);
  Pose q = p.random_pose(rng);
  EXPECT_EQ(q[6], 0.5);
  EXPECT_EQ(q[7], 0.2);
  for (int k = 0; k < 50; ++k) {
    p.random_move(q, rng);
    EXPECT_EQ(q[6], 0.5);
    const double steps = q[5] / (M_PI / 2);
    EXPECT_NEAR(steps, std::round(steps), 1e-12);
  }
}

TEST(LayoutProblem, GradientOfInertiaAngleNearEqualMoments) {
  // Ixx = Iyy (positions mirror in x <-> y) with a product: the angle of the
  // axes is undefined, the constraint measures the moment gap instead.
  const LayoutProblem p(spec_from(R"(
domains: [{face: f, z: 0, side: above, outline: {shape: circle, radius: 1}}]
components:
  - {name: A, shape: cylinder, radius: 0.05, height: 0.1, mass: 2, face: f}
  - {name: B, shape: cylinder, radius: 0.05, height: 0.1, mass: 2, face: f}
constraints:
  inertia_angle: {max: 0.01 rad}
objective: moments
optimizer: {tolerance: 1 mm}
)"));
  const Pose q = {0.1, 0.3, 0, 0.3, 0.1, 0};
  Evaluation e;
  p.evaluate(q, 1.0, nullptr, &e);
  EXPECT_GT(e.max_other, 0);
  expect_gradient_matches(p, q, 1.0);
  // Closer than the resolution (2 m L tol = 4e-3 kg m^2): satisfied.
  const Pose close = {0.1, 0.1005, 0, 0.1005, 0.1, 0};
  p.evaluate(close, 1.0, nullptr, &e);
  EXPECT_EQ(e.max_other, 0);
}
