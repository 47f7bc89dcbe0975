// The penalised layout function: analytic gradients against central
// differences for every term, the circle overlap measure, the broad phase.
#include <gtest/gtest.h>

#include "satlayout/io/spec_node.hpp"
#include "satlayout/layout/internal/layout_problem_probe.hpp"
#include "satlayout/layout/layout_problem.hpp"
#include "satlayout/layout/layout_quantities.hpp"
#include "satlayout/layout/layout_verifier.hpp"
#include "satlayout/layout/layout_spec_reader.hpp"

#include <array>
#include <cmath>
#include <string>
#include <thread>

#include "two_face_layout.hpp"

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

const std::string kBoxes = std::string(layout_testing::kTwoFaceDomainsAndParts) + R"(fixed_parts:
  - {name: S, shape: box, size: [1, 1, 0.02], mass: 20, position: [0.01, -0.02, 0], rotation_deg: 5}
objective: {products: 1, moments: 0.3}
optimizer: {circle_accuracy: 0.01}
)";

// A pose where A, B, C overlap each other, A sticks out of the outline and
// into both keep-outs, D overlaps E and leaves the circle.
Pose crowded_pose() { return layout_testing::kCrowdedPose; }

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
  const Pose& q = layout_testing::kSpreadPose;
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
  const Pose& q = layout_testing::kSpreadPose;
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
    const Pose& q = layout_testing::kSpreadPose;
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
  const std::size_t candidates = LayoutProblemProbe::candidate_pairs(p, q);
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

namespace {

// n parts over two faces: a round plate with a round and a rotated
// rectangular keep-out, and a rotated rectangular deck with both kinds of
// keep-out; boxes (free, 90-degree steps, aspect up to 1:5) and cylinders.
// `size` scales the parts: large ones pile up (dense), small ones spread
// (sparse, most parts clear of every boundary and of each other).
LayoutSpec mixed_spec(int n, double size, std::uint64_t seed) {
  Rng rng(seed);
  std::string y = R"(domains:
  - {face: plate, z: 0.1, side: above, outline: {shape: circle, radius: 0.5, center: [0.02, -0.01]},
     keep_outs: [{shape: circle, radius: 0.12}, {shape: rectangle, size: [0.2, 0.06], center: [0.3, 0.1], rotation_deg: 25}]}
  - {face: deck, z: -0.1, side: below, outline: {shape: rectangle, size: [1.2, 0.9], center: [0.05, 0], rotation_deg: 8},
     keep_outs: [{shape: rectangle, size: [0.3, 0.2], center: [-0.2, 0.1], rotation_deg: -15}, {shape: circle, radius: 0.1, center: [0.3, -0.2]}]}
components:
)";
  for (int i = 0; i < n; ++i) {
    const std::string face = i % 2 ? "deck" : "plate";
    const std::string name = "P" + std::to_string(i);
    const double mass = uniform(rng, 0.5, 8);
    if (i % 3 == 2) {
      y += "  - {name: " + name + ", shape: cylinder, radius: " + std::to_string(size * uniform(rng, 0.3, 0.6)) +
           ", height: 0.1, mass: " + std::to_string(mass) + ", face: " + face + "}\n";
    } else {
      const double a = size * uniform(rng, 0.4, 1.0), b = a / uniform(rng, 1, 5);
      y += "  - {name: " + name + ", shape: box, size: [" + std::to_string(a) + ", " + std::to_string(b) +
           ", 0.1], mass: " + std::to_string(mass) + ", face: " + face +
           ", rotation: " + (i % 3 == 0 ? "free" : "steps90") + "}\n";
    }
  }
  y += R"(constraints:
  com: {expected: [0.01, 0], tolerance: [0.003, 0.003]}
  near: [{a: P0, b: P2, distance: 0.1}]
  far: [{a: P1, b: P3, distance: 0.5}]
  near_wall: [{part: P1, wall: +x, distance: 0.02}, {part: P0, wall: outline, distance: 0.01}]
  inertia_angle: {max: 0.05 rad}
objective: {products: 1, moments: 0.2}
optimizer: {circle_accuracy: 0.005}
)";
  return spec_from(y);
}

// A random pose drawn 20 % towards the faces' origin: its parts crowd.
Pose drawn_inwards(const LayoutProblem& p, Rng& rng) {
  Pose q = p.random_pose(rng);
  for (std::size_t i = 0; i < q.size(); i += 3) {
    q[i] *= 0.8;
    q[i + 1] *= 0.8;
  }
  return q;
}

// The pruned evaluation against the straightforward one: φ, every summary
// and every gradient entry to 1e-12 relative (of the largest entry).
void expect_same_as_reference(const LayoutProblem& p, const Pose& q, double r, double margin, const char* what) {
  Pose g, g_ref;
  Evaluation e, e_ref;
  const double phi = p.evaluate(q, r, &g, &e, margin);
  const double phi_ref = LayoutProblemProbe::evaluate_reference(p, q, r, &g_ref, &e_ref, margin);
  ASSERT_GT(e_ref.penalty_sum, 0) << what << ": the pose must violate something";
  EXPECT_NEAR(phi, phi_ref, 1e-12 * std::abs(phi_ref)) << what;
  EXPECT_NEAR(e.penalty_sum, e_ref.penalty_sum, 1e-12 * e_ref.penalty_sum) << what;
  EXPECT_NEAR(e.objective, e_ref.objective, 1e-12 * std::abs(e_ref.objective)) << what;
  EXPECT_EQ(e.max_overlap, e_ref.max_overlap) << what;
  EXPECT_EQ(e.max_violation, e_ref.max_violation) << what;
  EXPECT_EQ(e.max_other, e_ref.max_other) << what;
  ASSERT_EQ(g.size(), g_ref.size());
  double scale = 0;
  for (double v : g_ref) scale = std::max(scale, std::abs(v));
  ASSERT_GT(scale, 0);
  for (std::size_t k = 0; k < g.size(); ++k) EXPECT_NEAR(g[k], g_ref[k], 1e-12 * scale) << what << ", entry " << k;
  // the constraints alone (objective weight 0) agree as well
  Pose g0, g0_ref;
  EXPECT_NEAR(p.evaluate(q, r, &g0, nullptr, margin, 0.0), LayoutProblemProbe::evaluate_reference(p, q, r, &g0_ref, nullptr, margin, 0.0),
              1e-12 * std::abs(phi_ref))
      << what;
  for (std::size_t k = 0; k < g0.size(); ++k) EXPECT_NEAR(g0[k], g0_ref[k], 1e-12 * scale) << what << ", entry " << k;
  // merit (the optimiser's entry point) agrees with evaluate
  std::vector<double> x, gx;
  p.to_variables(q, x);
  EXPECT_EQ(p.merit(x, q, r, &gx, margin), phi) << what;
}

}  // namespace

TEST(LayoutProblem, PrunedEvaluationEqualsTheStraightforwardOne) {
  struct Case {
    const char* name;
    int n;
    double size;
  };
  for (const Case c : {Case{"dense", 40, 0.2}, Case{"sparse", 60, 0.06}, Case{"crowded", 120, 0.12}}) {
    const LayoutProblem p(mixed_spec(c.n, c.size, 11));
    Rng rng(5);
    for (int trial = 0; trial < 4; ++trial) {
      Pose q = p.random_pose(rng);
      // Half the trials near contact: parts pulled towards their face centre
      // so that many bounding circles just touch, and some sit on a boundary.
      if (trial % 2) {
        for (std::size_t i = 0; i < q.size(); i += 3) {
          q[i] *= 0.8;
          q[i + 1] *= 0.8;
        }
      }
      const std::string what = std::string(c.name) + " trial " + std::to_string(trial);
      expect_same_as_reference(p, q, 100.0, 0, what.c_str());
      expect_same_as_reference(p, q, 1e4, 1e-3, what.c_str());
    }
  }
}

// Evaluate keeps a contact list (the circle pairs and boundaries a circle
// could reach) while no part has moved by half its skin, one circle
// accuracy: evaluations on a kept list, after small moves and turns, equal
// the straightforward ones, and bit for bit the ones on a list built at
// that very pose (the order of the sums is the list's canonical one), so
// which list a thread happened to keep never shows.
TEST(LayoutProblem, KeptContactListsGiveTheFreshEvaluationBitForBit) {
  const LayoutProblem p(mixed_spec(40, 0.2, 11));
  const LayoutProblem other(mixed_spec(12, 0.1, 4));  // evaluated between: its lists replace p's
  const double accuracy = p.spec().circle_accuracy;
  Rng rng(9);
  Pose q = drawn_inwards(p, rng);
  auto fresh = [&](const Pose& at, Pose& g, double weight = 100.0, double margin = 0) {
    Rng r(1);
    Pose g_other;
    other.evaluate(other.random_pose(r), weight, &g_other);
    return p.evaluate(at, weight, &g, nullptr, margin);
  };
  Pose g_first;
  p.evaluate(q, 100.0, &g_first);  // builds p's list at q
  // Small steps from q, as a local solve takes them: each within the skin.
  for (int step = 1; step <= 6; ++step) {
    for (std::size_t i = 0; i < q.size(); i += 3) {
      q[i] += 0.03 * accuracy * uniform(rng, -1, 1);
      q[i + 1] += 0.03 * accuracy * uniform(rng, -1, 1);
      q[i + 2] += 0.02 * uniform(rng, -1, 1) * accuracy;
    }
    Pose g_kept, g_fresh;
    Evaluation e_kept;
    const double kept = p.evaluate(q, 100.0, &g_kept, &e_kept);
    const double built = fresh(q, g_fresh);
    ASSERT_GT(e_kept.penalty_sum, 0) << "the pose must overlap somewhere";
    EXPECT_EQ(kept, built) << "step " << step;
    EXPECT_EQ(g_kept, g_fresh) << "step " << step;
    expect_same_as_reference(p, q, 100.0, 0, ("step " + std::to_string(step)).c_str());
  }
  // A reference evaluation of another problem on this thread replaces the
  // circles the kept list would refill: the next evaluation builds anew.
  {
    Rng r(2);
    LayoutProblemProbe::evaluate_reference(other, other.random_pose(r), 100.0, nullptr);
    q[3] += 0.01 * accuracy;
    Pose g_kept, g_fresh;
    const double kept = p.evaluate(q, 100.0, &g_kept);
    EXPECT_EQ(kept, fresh(q, g_fresh)) << "after another problem's reference evaluation";
    EXPECT_EQ(g_kept, g_fresh);
  }
  // Moves past the skin (a part relocated, one turned) rebuild the list.
  q[0] += 0.05;
  q[5] += 0.7;
  expect_same_as_reference(p, q, 100.0, 0, "moved past the skin");
  Pose g_a, g_b;
  const double a = p.evaluate(q, 1e4, &g_a, nullptr, 1e-3);
  EXPECT_EQ(a, fresh(q, g_b, 1e4, 1e-3));
  EXPECT_EQ(g_a, g_b);
}

TEST(LayoutProblem, UpdatedContactListsGiveTheFreshEvaluationBitForBit) {
  // As the annealing goes: a move relocates or swaps one or two parts (past
  // the skin: the list is updated for them), then a local solve takes small
  // steps of every part; now and then many parts jump (built whole).
  const LayoutProblem p(mixed_spec(40, 0.2, 11));
  const LayoutProblem other(mixed_spec(12, 0.1, 4));
  const double accuracy = p.spec().circle_accuracy;
  Rng rng(5);
  Pose q = drawn_inwards(p, rng);
  Pose g0;
  p.evaluate(q, 100.0, &g0);
  const auto before = LayoutProblemProbe::thread_contact_list_counts();
  for (int step = 1; step <= 60; ++step) {
    if (step % 20 == 0) {
      for (std::size_t i = 0; i < q.size(); i += 3) q[i] += 0.3 * accuracy;  // every part past its allowance
    } else if (step % 3 == 0) {
      p.random_move(q, rng);
    } else {
      for (std::size_t i = 0; i < q.size(); i += 3) {
        q[i] += 0.04 * accuracy * uniform(rng, -1, 1);
        q[i + 1] += 0.04 * accuracy * uniform(rng, -1, 1);
      }
    }
    const std::string what = "step " + std::to_string(step);
    Pose g_listed, g_fresh;
    const double listed = p.evaluate(q, 100.0, &g_listed);
    expect_same_as_reference(p, q, 100.0, 0, what.c_str());  // the list kept: not touched
    Pose g_other;
    Rng r(1);
    other.evaluate(other.random_pose(r), 100.0, &g_other);  // p's next evaluation builds its list whole
    EXPECT_EQ(listed, p.evaluate(q, 100.0, &g_fresh)) << what;
    EXPECT_EQ(g_listed, g_fresh) << what;
  }
  const auto after = LayoutProblemProbe::thread_contact_list_counts();
  EXPECT_GE(after.updated - before.updated, 15u) << "the moves must be met by updates";
}

TEST(LayoutProblem, AnUpdatedListWidensThePairsOfPartsThatStay) {
  // Skin s = 1 cm. P1 drifts 0.45 s right, within its allowance (0.49 s);
  // P0 jumps in to a gap of 1.3 s from it (the list is updated for P0).
  // Then P1 drifts back 0.9 s towards P0 (still within its allowance of
  // where its entries were built) and P0 0.45 s towards P1: they overlap by
  // 0.05 s. Built with the skin alone the pair would have been left out;
  // the skin plus P1's drift (1.45 s) keeps it.
  const LayoutProblem p(spec_from(R"(domains:
  - {face: plate, z: 0.1, side: above, outline: {shape: circle, radius: 1.0}}
components:
  - {name: P0, shape: cylinder, radius: 0.05, height: 0.1, mass: 1, face: plate}
  - {name: P1, shape: cylinder, radius: 0.05, height: 0.1, mass: 1, face: plate}
  - {name: P2, shape: cylinder, radius: 0.05, height: 0.1, mass: 1, face: plate}
  - {name: P3, shape: cylinder, radius: 0.05, height: 0.1, mass: 1, face: plate}
objective: moments
optimizer: {circle_accuracy: 0.01}
)"));
  const double s = 0.01;
  Pose q = {0.5, 0, 0, 0, 0, 0, 0, 0.5, 0, 0, -0.5, 0};
  auto phase = [&](const char* what) {
    const auto before = LayoutProblemProbe::thread_contact_list_counts();
    Pose g, g_ref;
    Evaluation e, e_ref;
    const double phi = p.evaluate(q, 100.0, &g, &e);
    const double phi_ref = LayoutProblemProbe::evaluate_reference(p, q, 100.0, &g_ref, &e_ref);
    EXPECT_EQ(phi, phi_ref) << what;
    EXPECT_EQ(e.max_overlap, e_ref.max_overlap) << what;
    for (std::size_t k = 0; k < g.size(); ++k) EXPECT_NEAR(g[k], g_ref[k], 1e-12 * std::abs(g_ref[k])) << what;
    const auto after = LayoutProblemProbe::thread_contact_list_counts();
    return std::array<std::uint64_t, 3>{after.kept - before.kept, after.updated - before.updated,
                                        after.built - before.built};
  };
  phase("built");
  q[3] = 0.45 * s;
  q[0] = q[3] - 0.1 - 1.3 * s;
  EXPECT_EQ(phase("P0 jumps in"), (std::array<std::uint64_t, 3>{0, 1, 0}));
  q[3] = -0.45 * s;
  q[0] += 0.45 * s;
  const auto counts = phase("both drift together");
  EXPECT_EQ(counts, (std::array<std::uint64_t, 3>{1, 0, 0}));
  Evaluation e;
  p.evaluate(q, 100.0, nullptr, &e);
  EXPECT_NEAR(e.max_overlap, 0.05 * s, 1e-12);
}

TEST(LayoutProblem, PrunedEvaluationIsExactWithoutOverlap) {
  // Four parts clear of each other and of every boundary: no circle is
  // in contact, so the pruned form skips every circle; same φ and gradient.
  const LayoutProblem p(mixed_spec(4, 0.05, 3));
  const Pose q = {-0.25, 0.25, 0.3, -0.3, -0.3, 0, -0.1, -0.3, 0, 0.2, 0.2, 0};
  Pose g, g_ref;
  Evaluation e, e_ref;
  const double phi = p.evaluate(q, 100.0, &g, &e);
  EXPECT_EQ(phi, LayoutProblemProbe::evaluate_reference(p, q, 100.0, &g_ref, &e_ref));
  EXPECT_EQ(e.max_overlap, 0);
  EXPECT_EQ(e_ref.max_overlap, 0);
  for (std::size_t k = 0; k < g.size(); ++k) EXPECT_NEAR(g[k], g_ref[k], 1e-12 * std::abs(g_ref[k]) + 1e-300) << k;
}

TEST(LayoutProblem, ObjectiveAfterSwapsIsTheObjectiveOfTheSwappedPose) {
  // Both faces, free and stepped boxes and cylinders, products
  // and moments: each exchange ranked without geometry equals the full
  // evaluation of the pose with that exchange made.
  const LayoutProblem p(mixed_spec(12, 0.12, 7));
  Rng rng(3);
  const Pose q = p.random_pose(rng);
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  const auto& parts = p.spec().components;
  for (std::size_t i = 0; i < parts.size(); ++i)
    for (std::size_t j = i + 1; j < parts.size(); ++j)
      if (parts[i].domain == parts[j].domain) pairs.emplace_back(i, j);
  ASSERT_GT(pairs.size(), 20u);
  const SwapObjectives f = p.objective_after_swaps(q, pairs);
  ASSERT_EQ(f.after.size(), pairs.size());
  Evaluation now;
  p.evaluate(q, 1, nullptr, &now);
  EXPECT_EQ(f.now, now.objective);  // formed as the evaluation forms it
  int changed = 0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    Pose t = q;
    const auto [i, j] = pairs[k];
    swap_positions(t, i, j);
    Evaluation e;
    p.evaluate(t, 1, nullptr, &e);
    EXPECT_NEAR(f.after[k], e.objective, 1e-12 * std::abs(e.objective)) << i << " " << j;
    if (std::abs(e.objective - now.objective) > 1e-6 * now.objective) ++changed;
  }
  EXPECT_GT(changed, static_cast<int>(pairs.size()) / 2);  // the exchanges do move the objective
}

TEST(LayoutProblem, DoubleExchangesAreThoseWhoseCoMStaysNearItsBox) {
  // Every two disjoint exchanges of one face at once: the doubles reported
  // are exactly those whose CoM (from the verifier's mass properties of the
  // pose with both made) ends within the allowance outside the CoM box, or
  // no farther out than the pose's own CoM; each with the objective of that
  // pose. The box is centred on the pose's CoM so that some doubles stay
  // inside and some do not.
  LayoutSpec spec = mixed_spec(12, 0.12, 7);
  Rng rng(3);
  const Pose q = LayoutProblem(spec).random_pose(rng);
  spec.com.expected = verify_layout(spec, q).mass_properties.com_B.head<2>();
  spec.com.tolerance = Eigen::Vector2d(0.002, 0.003);
  const LayoutProblem p(spec);
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  const auto& parts = spec.components;
  for (std::size_t i = 0; i < parts.size(); ++i)
    for (std::size_t j = i + 1; j < parts.size(); ++j)
      if (parts[i].domain == parts[j].domain) pairs.emplace_back(i, j);
  const double allowance = 0.004;
  const SwapObjectives f = p.objective_after_swaps(q, pairs, allowance);
  EXPECT_TRUE(p.objective_after_swaps(q, pairs).doubles.empty());  // off by default
  ASSERT_EQ(f.after, p.objective_after_swaps(q, pairs).after);     // the single ones as without doubles
  auto excess = [&](const Pose& t) {
    return com_box_excess(spec.com, verify_layout(spec, t).mass_properties.com_B.head<2>());
  };
  ASSERT_EQ(excess(q), 0);
  std::size_t next = 0, kept = 0, left = 0;
  for (std::size_t a = 0; a < pairs.size(); ++a)
    for (std::size_t b = a + 1; b < pairs.size(); ++b) {
      const auto [i, j] = pairs[a];
      const auto [k, l] = pairs[b];
      if (i == k || i == l || j == k || j == l) continue;
      Pose t = q;
      swap_positions(t, i, j);
      swap_positions(t, k, l);
      const double e = excess(t);
      const bool reported = next < f.doubles.size() && f.doubles[next].first == a && f.doubles[next].second == b;
      if (std::abs(e - allowance) < 1e-9) {  // on the edge: either verdict is rounding
        next += reported;
        continue;
      }
      EXPECT_EQ(reported, e <= allowance) << a << " " << b << " excess " << e;
      if (!reported) {
        ++left;
        continue;
      }
      ++kept;
      Evaluation ev;
      p.evaluate(t, 1, nullptr, &ev);
      EXPECT_NEAR(f.doubles[next].after, ev.objective, 1e-12 * std::abs(ev.objective)) << a << " " << b;
      ++next;
    }
  EXPECT_EQ(next, f.doubles.size());  // in (a, b) order, none other
  EXPECT_GT(kept, 10u) << left;       // some stay near the box
  EXPECT_GT(left, 10u);               // and some do not
}

TEST(LayoutProblem, ConcurrentEvaluationsGiveTheSameResults) {
  // Per-thread scratch: two threads evaluating different poses of one
  // problem at once get what one thread gets alone.
  const LayoutProblem p(mixed_spec(60, 0.12, 4));
  Rng rng(9);
  std::vector<Pose> poses;
  for (int k = 0; k < 8; ++k) poses.push_back(p.random_pose(rng));
  std::vector<double> alone(poses.size()), together(poses.size());
  std::vector<Pose> g_alone(poses.size()), g_together(poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k) alone[k] = p.evaluate(poses[k], 10.0, &g_alone[k]);
  auto work = [&](std::size_t start) {
    for (int rep = 0; rep < 20; ++rep)
      for (std::size_t k = start; k < poses.size(); k += 2) together[k] = p.evaluate(poses[k], 10.0, &g_together[k]);
  };
  std::thread t0(work, 0), t1(work, 1);
  t0.join();
  t1.join();
  for (std::size_t k = 0; k < poses.size(); ++k) {
    EXPECT_EQ(together[k], alone[k]) << k;
    EXPECT_EQ(g_together[k], g_alone[k]) << k;
  }
}
