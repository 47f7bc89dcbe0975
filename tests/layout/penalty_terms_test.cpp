// Each term of the smooth layout model on its own: analytic gradient against
// central differences, and the exterior penalty's bookkeeping.
#include <gtest/gtest.h>

#include <numbers>

#include "satlayout/io/spec_node.hpp"
#include "satlayout/layout/circle_cover.hpp"
#include "satlayout/layout/layout_quantities.hpp"
#include "satlayout/layout/layout_spec_reader.hpp"
#include "satlayout/layout/penalty_terms.hpp"

#include <cmath>
#include <functional>
#include <string>

#include "two_face_layout.hpp"

using namespace satlayout;
using namespace satlayout::layout;

namespace {

using Eval = std::function<double(const std::vector<double>&, std::vector<double>*)>;

// The gradient `eval` returns against central differences at x; the value
// must not vanish (else the test would prove nothing).
void expect_gradient(const Eval& eval, const std::vector<double>& x, double h = 1e-6) {
  std::vector<double> g;
  const double v = eval(x, &g);
  ASSERT_GT(std::abs(v), 0) << "the test point must make the term non-zero";
  ASSERT_EQ(g.size(), x.size());
  double scale = 0;
  for (double e : g) scale = std::max(scale, std::abs(e));
  ASSERT_GT(scale, 0);
  for (std::size_t k = 0; k < x.size(); ++k) {
    std::vector<double> a = x, b = x;
    a[k] += h;
    b[k] -= h;
    const double num = (eval(a, nullptr) - eval(b, nullptr)) / (2 * h);
    EXPECT_NEAR(g[k], num, 1e-6 * scale + 1e-6 * std::abs(num)) << "entry " << k;
  }
}

// A pose term: φ = r Σ max(0, g)² of the term alone.
using PoseTerm = std::function<void(const Pose&, ExteriorPenalty&, Pose&)>;
Eval pose_eval(PoseTerm term, double r) {
  return [=](const std::vector<double>& q, std::vector<double>* grad) {
    ExteriorPenalty pen(r, 0);
    Pose g(q.size(), 0.0);
    term(q, pen, g);
    if (grad) *grad = g;
    return r * pen.sum();
  };
}

// A term of the inertia tensor: x = (Ixx, Iyy, Izz, Ixy, Iyz, Ixz), the
// products entering both symmetric entries.
using InertiaTerm = std::function<double(const Eigen::Matrix3d&, ExteriorPenalty&, MassSensitivity&)>;
Eval inertia_eval(InertiaTerm term, double r) {
  return [=](const std::vector<double>& x, std::vector<double>* grad) {
    Eigen::Matrix3d I;
    I << x[0], x[3], x[5], x[3], x[1], x[4], x[5], x[4], x[2];
    ExteriorPenalty pen(r, 0);
    MassSensitivity s;
    const double extra = term(I, pen, s);
    const Eigen::Matrix3d& G = s.d_inertia;
    if (grad) *grad = {G(0, 0), G(1, 1), G(2, 2), G(0, 1) + G(1, 0), G(1, 2) + G(2, 1), G(0, 2) + G(2, 0)};
    return extra + r * pen.sum();
  };
}

LayoutSpec spec_from(const std::string& yaml) { return read_layout_spec(load_spec_text(yaml, "test.yaml")); }

const std::string kSpec = std::string(layout_testing::kTwoFaceDomainsAndParts) + R"(constraints:
  near: [{a: A, b: C, distance: 0.05}]
  far: [{a: A, b: B, distance: 0.6}, {a: D, b: E, distance: 0.5}]
  near_wall: [{part: A, wall: +x, distance: 0.01}, {part: B, wall: -y, distance: 0.02}, {part: D, wall: outline, distance: 0.01}]
objective: products
)";

// Two offset circles per part (rotation moves them).
std::vector<std::vector<LocalCircle>> two_circles(std::size_t n) {
  return std::vector<std::vector<LocalCircle>>(
      n, {LocalCircle{Eigen::Vector2d(0.06, 0.01), 0.07}, LocalCircle{Eigen::Vector2d(-0.05, 0.02), 0.06}});
}

const Pose& kCrowded = layout_testing::kCrowdedPose;
const Pose& kSpread = layout_testing::kSpreadPose;

}  // namespace

TEST(ExteriorPenalty, SumsSquaresOfViolationsOnlyAndTracksTheLargest) {
  ExteriorPenalty pen(10, 0.01);
  EXPECT_EQ(pen.geometric(-0.2, 2.0), 0.0);          // clear: no penalty
  EXPECT_DOUBLE_EQ(pen.geometric(0.4, 2.0), 2 * 10 * 0.2);  // 2 r g with g = depth / L
  EXPECT_DOUBLE_EQ(pen.other(0.02), 2 * 10 * 0.03);  // tightened by the margin
  EXPECT_EQ(pen.other(-0.5), 0.0);
  EXPECT_DOUBLE_EQ(pen.sum(), 0.2 * 0.2 + 0.03 * 0.03);
  EXPECT_DOUBLE_EQ(pen.max_violation(), 0.2);
  EXPECT_DOUBLE_EQ(pen.max_overlap(), 0.4);
  EXPECT_DOUBLE_EQ(pen.max_other(), 0.03);
}

TEST(PenaltyTerms, OverlapGradient) {
  const auto local = two_circles(5);
  const std::vector<double> bound(5, 0.08 + 0.062);
  // Every pair of a face: A, B, C on top; D, E at the bottom.
  const std::vector<std::pair<std::size_t, std::size_t>> pairs = {{0, 1}, {0, 2}, {1, 2}, {3, 4}};
  const Eval e = pose_eval(
      [&](const Pose& q, ExteriorPenalty& pen, Pose& g) {
        add_overlap_term_reference(make_circle_scene(local, q), pairs, 0.6, pen, g);
      },
      100.0);
  expect_gradient(e, kCrowded);
}

TEST(PenaltyTerms, DomainGradient) {
  const LayoutSpec spec = spec_from(kSpec);
  const auto local = two_circles(5);
  const Eval e = pose_eval(
      [&](const Pose& q, ExteriorPenalty& pen, Pose& g) {
        add_domain_term_reference(spec, make_circle_scene(local, q), 0.6, pen, g);
      },
      100.0);
  expect_gradient(e, kCrowded);
}

// The forms LayoutProblem::evaluate uses: a contact list built at q with
// `skin` (its pruning), then the listed terms.
void listed_overlap(const CircleScene& scene, const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                    const Pose& q, const std::vector<double>& bound, const std::vector<Eigen::Vector2d>& half,
                    double skin, ExteriorPenalty& pen, Pose& g) {
  ContactList list;
  std::vector<std::size_t> scratch;
  build_contact_list(scene, pairs, q, bound, half, skin, 1, list, scratch);
  add_overlap_term_listed(scene, list, 0.6, pen, g);
}
void listed_domain(const LayoutSpec& spec, const DomainFrames& frames, const CircleScene& scene, const Pose& q,
                   const std::vector<double>& bound, const std::vector<Eigen::Vector2d>& half, double skin,
                   ExteriorPenalty& pen, Pose& g) {
  ContactList list;
  build_boundary_list(spec, frames, scene, q, bound, half, skin, list);
  add_domain_term_listed(spec, frames, scene, list, 0.6, pen, g);
}

TEST(PenaltyTerms, PrunedOverlapAndDomainGradients) {
  // The forms LayoutProblem::evaluate uses (contact lists: circles pruned
  // against the parts' bounding circles and extent rectangles) on their own.
  const LayoutSpec spec = spec_from(kSpec);
  const auto local = two_circles(5);
  const std::vector<double> bound(5, 0.08 + 0.062);
  std::vector<Eigen::Vector2d> half;
  for (const auto& c : local) half.push_back(circle_half_extent(c));
  const std::vector<std::pair<std::size_t, std::size_t>> pairs = {{0, 1}, {0, 2}, {1, 2}, {3, 4}};
  const DomainFrames frames = domain_frames(spec);
  expect_gradient(pose_eval(
                      [&](const Pose& q, ExteriorPenalty& pen, Pose& g) {
                        listed_overlap(make_circle_scene(local, q), pairs, q, bound, half, 0.005, pen, g);
                      },
                      100.0),
                  kCrowded);
  expect_gradient(pose_eval(
                      [&](const Pose& q, ExteriorPenalty& pen, Pose& g) {
                        listed_domain(spec, frames, make_circle_scene(local, q), q, bound, half, 0.005, pen, g);
                      },
                      100.0),
                  kCrowded);
}

TEST(PenaltyTerms, PrunedOverlapKeepsEveryTouchingPairOfLongBoxes) {
  // Two 0.6 m x 0.1 m boxes (1:6) side by side, as a dense layout packs
  // them: their bounding circles overlap widely, so the extent rectangles
  // do the pruning. At gaps from a clear 2 mm to an 8 mm overlap of the
  // rectangles (the cover bulges up to 5 mm past each box), at several
  // relative angles, the pruned term must sum the very same circle pairs.
  const std::vector<std::vector<LocalCircle>> local = {cover_box(0.6, 0.1, 0.005), cover_box(0.6, 0.1, 0.005)};
  std::vector<double> bound;
  std::vector<Eigen::Vector2d> half;
  for (const auto& c : local) {
    bound.push_back(circle_bound_radius(c));
    half.push_back(circle_half_extent(c));
  }
  EXPECT_NEAR(half[0].x(), 0.3, 0.005 + 1e-12);  // the cover bulges at most `accuracy` past the box
  EXPECT_GE(half[0].x(), 0.3);
  EXPECT_NEAR(half[0].y(), 0.05, 0.005 + 1e-12);
  EXPECT_GE(half[0].y(), 0.05);
  const std::vector<std::pair<std::size_t, std::size_t>> pairs = {{0, 1}};
  int touching = 0;
  for (double angle : {0.0, 0.02, 0.3, 1.2, 0.5 * std::numbers::pi})
    for (double gap : {-8e-3, -4e-3, -1e-3, 0.0, 2e-3})
      for (double slide : {0.0, 0.25}) {
        // Box 1 turned by `angle` about its centre, placed beside box 0 so
        // that their extent rectangles are `gap` apart along y.
        const double c = std::cos(angle), s = std::sin(angle);
        const double reach_y = std::abs(s) * half[1].x() + std::abs(c) * half[1].y();
        const Pose q = {0.0, 0.0, 0.0, slide, half[0].y() + reach_y + gap, angle};
        const CircleScene scene = make_circle_scene(local, q);
        ExteriorPenalty reference(100, 0);
        Pose g_ref(6, 0.0);
        add_overlap_term_reference(scene, pairs, 0.6, reference, g_ref);
        for (double skin : {6e-10, 0.005}) {  // rounding's slack, the evaluation's skin
          ExteriorPenalty pruned(100, 0);
          Pose g(6, 0.0);
          listed_overlap(scene, pairs, q, bound, half, skin, pruned, g);
          EXPECT_EQ(pruned.sum(), reference.sum()) << angle << " " << gap << " " << slide << " " << skin;
          EXPECT_EQ(pruned.max_overlap(), reference.max_overlap()) << angle << " " << gap << " " << slide;
          for (int k = 0; k < 6; ++k) EXPECT_EQ(g[k], g_ref[k]) << angle << " " << gap << " " << slide << " " << k;
        }
        touching += reference.sum() > 0;
      }
  EXPECT_GT(touching, 10);  // the cases do overlap
  EXPECT_LT(touching, 50);  // and some are clear
}

TEST(PenaltyTerms, PrunedDomainTermIsTheReferenceBitForBit) {
  // One part's fine cover swept over its face, past the sides and corners of
  // the outline and both keep-outs, at several angles: part A (top, the
  // rotated rectangle with a round and a rectangular keep-out) and part D
  // (bottom, the disc), each as its own box and as a long 0.6 m x 0.1 m one
  // (1:6, whose bounding circle is wide and whose extent rectangle prunes).
  // The pruned term (sides and keep-outs a part's bounding circle or extent
  // rectangle clears skipped, circles clear of a rectangular keep-out by
  // either axis skipped) must sum the very same terms in the same order as
  // the reference.
  const LayoutSpec spec = spec_from(kSpec);
  const DomainFrames frames = domain_frames(spec);
  struct Sweep {
    std::size_t part;
    double a, b;  // the box swept
    double half_span;
  };
  for (const Sweep sweep : {Sweep{0, 0.3, 0.12, 0.65}, Sweep{0, 0.6, 0.1, 0.65}, Sweep{3, 0.2, 0.1, 0.6},
                            Sweep{3, 0.6, 0.1, 0.6}}) {
    std::vector<std::vector<LocalCircle>> local = {cover_box(0.3, 0.12, 0.005), cover_box(0.25, 0.2, 0.005),
                                                   {LocalCircle{Eigen::Vector2d::Zero(), 0.08}},
                                                   cover_box(0.2, 0.1, 0.005),
                                                   {LocalCircle{Eigen::Vector2d::Zero(), 0.1}}};
    local[sweep.part] = cover_box(sweep.a, sweep.b, 0.005);
    std::vector<double> bound;
    std::vector<Eigen::Vector2d> half;
    for (const auto& c : local) {
      bound.push_back(circle_bound_radius(c));
      half.push_back(circle_half_extent(c));
    }
    const std::size_t k0 = 3 * sweep.part;
    int touching = 0, clear = 0;
    for (double angle : {0.0, 0.17, 0.9, 0.5 * std::numbers::pi})
      for (double x = -sweep.half_span; x <= sweep.half_span + 0.05; x += 0.05)
        for (double y = -0.55; y <= 0.55; y += 0.05) {
          Pose q = layout_testing::kSpreadPose;
          q[k0] = x;
          q[k0 + 1] = y;
          q[k0 + 2] = angle;
          const CircleScene scene = make_circle_scene(local, q);
          ExteriorPenalty pruned(100, 0), reference(100, 0), wide(100, 0);
          Pose g(q.size(), 0.0), g_ref(q.size(), 0.0), g_wide(q.size(), 0.0);
          listed_domain(spec, frames, scene, q, bound, half, 6e-10, pruned, g);
          listed_domain(spec, frames, scene, q, bound, half, 0.005, wide, g_wide);
          add_domain_term_reference(spec, scene, 0.6, reference, g_ref);
          const std::string at = std::to_string(sweep.part) + " " + std::to_string(sweep.a) + " " +
                                 std::to_string(angle) + " " + std::to_string(x) + " " + std::to_string(y);
          ASSERT_EQ(pruned.sum(), reference.sum()) << at;
          ASSERT_EQ(pruned.max_overlap(), reference.max_overlap()) << at;
          for (std::size_t k = 0; k < q.size(); ++k) ASSERT_EQ(g[k], g_ref[k]) << at << " entry " << k;
          ASSERT_EQ(wide.sum(), reference.sum()) << at << " (5 mm skin)";
          ASSERT_EQ(g_wide, g_ref) << at << " (5 mm skin)";
          (g_ref[k0] != 0 || g_ref[k0 + 1] != 0 ? touching : clear) += 1;
        }
    EXPECT_GT(touching, 100) << sweep.part << " " << sweep.a;  // the part meets a boundary in many of the poses
    EXPECT_GT(clear, 50) << sweep.part << " " << sweep.a;      // and is clear of all in many
  }
}

TEST(PenaltyTerms, PairDistanceGradient) {
  const LayoutSpec spec = spec_from(kSpec);
  const Eval e = pose_eval([&](const Pose& q, ExteriorPenalty& pen, Pose& g) { add_pair_distance_term(spec, q, 0.6, pen, g); },
                           10.0);
  expect_gradient(e, kSpread);
}

TEST(PenaltyTerms, NearWallGradientAndTheVerifiersDistance) {
  const LayoutSpec spec = spec_from(kSpec);
  const Eval e = pose_eval([&](const Pose& q, ExteriorPenalty& pen, Pose& g) { add_near_wall_term(spec, q, 0.6, pen, g); },
                           10.0);
  expect_gradient(e, kSpread);
  // Analytic: the circle of radius 0.5 at (0.2, 0.2): 0.5 − √0.08.
  EXPECT_NEAR(near_wall_distance(spec.domains[1], Wall::outline, Eigen::Vector2d(0.2, 0.2)), 0.5 - std::sqrt(0.08),
              1e-15);
}

TEST(PenaltyTerms, ComBoxGradient) {
  ComBox box;
  box.enabled = true;
  box.expected = {0.1, -0.05};
  box.tolerance = {0.001, 0.002};
  const Eval e = [&](const std::vector<double>& x, std::vector<double>* grad) {
    ExteriorPenalty pen(10, 0);
    MassSensitivity s;
    add_com_box_term(box, Eigen::Vector3d(x[0], x[1], x[2]), 0.6, pen, s);
    if (grad) *grad = {s.d_com[0], s.d_com[1], s.d_com[2]};
    return 10 * pen.sum();
  };
  expect_gradient(e, {0.13, -0.09, 0.4});
  expect_gradient(e, {0.05, 0.01, -0.2});
}

TEST(PenaltyTerms, ObjectiveGradientAndExactValue) {
  Objective obj;
  obj.w_products = 1;
  obj.w_moments = 0.3;
  double exact = 0;
  const Eval e = inertia_eval(
      [&](const Eigen::Matrix3d& I, ExteriorPenalty&, MassSensitivity& s) {
        const auto f = add_objective_term(obj, I, 2.0, 1e-6 * 2.0, s);
        exact = f.exact;
        return f.merit;
      },
      0.0);
  expect_gradient(e, {3, 4, 5, 0.2, -0.1, 0.05});
  e({3, 4, 5, 0.2, -0.1, 0.05}, nullptr);
  EXPECT_NEAR(exact, 0.2 + 0.1 + 0.05 + 0.3 * 12, 1e-12);  // |products| + 0.3 trace
}

TEST(PenaltyTerms, InertiaAngleGradientOnBothBranches) {
  InertiaAngleRule rule;
  rule.enabled = true;
  rule.max_rad = 0.01;
  const Eval e = inertia_eval(
      [&](const Eigen::Matrix3d& I, ExteriorPenalty& pen, MassSensitivity& s) {
        add_inertia_angle_term(rule, I, 2.0, 2e-6, 1e-3, pen, s);
        return 0.0;
      },
      10.0);
  expect_gradient(e, {3, 4, 5, 0.2, -0.1, 0.05});       // distinct moments: the angle form
  expect_gradient(e, {3, 3.002, 5, 0.001, 0.0, 0.0});  // gap above the resolution (the moment-gap form in xy)
}

TEST(PenaltyTerms, StabilityGradientAndTheVerifiersTerms) {
  for (StabilityRegion region : {StabilityRegion::a, StabilityRegion::b}) {
    StabilityRule rule;
    rule.region = region;
    const Eval e = inertia_eval(
        [&](const Eigen::Matrix3d& I, ExteriorPenalty& pen, MassSensitivity& s) {
          add_stability_term(rule, I, pen, s);
          return 0.0;
        },
        10.0);
    expect_gradient(e, {3, 4, 5, 0.2, -0.1, 0.05});
    // The values are the verifier's: g7 = (C − A)/A.
    EXPECT_DOUBLE_EQ(stability_terms(region, 3, 4, 5)[0], 2.0 / 3.0);
  }
}
