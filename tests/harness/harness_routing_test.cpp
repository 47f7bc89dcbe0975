#include "satlayout/harness/harness_routing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "box_geometry.hpp"

using namespace satlayout::harness;
using namespace satlayout::harness::testing;
using V = Eigen::Vector3d;

namespace {

double polyline_length(const std::vector<V>& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

// An independent route through given portals: every crossing parameter on
// a grid of n + 1 values, the run measured in body coordinates (a face's
// Manhattan run as |Δ·u| + |Δ·v|), the smallest kept.
double sampled_chain(const HarnessGeometry& g, const ConnectorPoint& a, const ConnectorPoint& b,
                     const std::vector<int>& portals, int n) {
  const auto run = [&](int face, const V& p, const V& q) {
    const V d = p - q;
    return std::abs(d.dot(g.faces[face].u_B)) + std::abs(d.dot(g.faces[face].v_B));
  };
  const auto drop = [&](const ConnectorPoint& c) { return std::abs((c.point_B - g.faces[c.face].center_B).dot(
                                                       g.faces[c.face].u_B.cross(g.faces[c.face].v_B))); };
  double best = 1e300;
  std::vector<int> idx(portals.size(), 0);
  while (true) {
    double l = drop(a) + drop(b);
    int face = a.face;
    V here = a.point_B;
    for (std::size_t j = 0; j < portals.size(); ++j) {
      const Portal& p = g.portals[portals[j]];
      const double t = static_cast<double>(idx[j]) / n;
      l += run(face, here, p.at(face, t)) + p.crossing_length(t);
      face = p.other(face);
      here = p.at(face, t);
    }
    l += run(face, here, b.point_B);
    best = std::min(best, l);
    std::size_t k = 0;
    while (k < idx.size() && ++idx[k] > n) idx[k++] = 0;
    if (k == idx.size()) break;
  }
  return best;
}

}  // namespace

TEST(HarnessRouting, AStraightRunOnOneFaceIsItsManhattanLengthPlusTheDrops) {
  const HarnessGeometry g = box_geometry();
  const ConnectorPoint a{kFloor1, V(-0.5, 0.2, 0.15)}, b{kFloor1, V(0.7, -0.3, 0.05)};
  const Route r = shortest_route(g, a, b);
  EXPECT_NEAR(r.length, 0.15 + 1.2 + 0.5 + 0.05, 1e-12);
  EXPECT_TRUE(r.portals.empty());
  EXPECT_NEAR(polyline_length(r.polyline_B), r.length, 1e-12);
}

// Floor to wall across their shared edge: 0.1 drop + 0.8 to the edge + 0.7
// along it (any crossing between the two y) + 1.2 up the wall + 0.05.
TEST(HarnessRouting, AnLShapedRunCrossesTheSharedEdge) {
  const HarnessGeometry g = box_geometry();
  const ConnectorPoint a{kFloor1, V(0.2, 0.3, 0.1)}, b{kWallX, V(0.95, -0.4, 1.2)};
  const Route r = shortest_route(g, a, b);
  EXPECT_NEAR(r.length, 2.85, 1e-12);
  ASSERT_EQ(r.portals.size(), 1u);
  EXPECT_EQ(g.portals[r.portals[0]].name, "floor1/wall+X");
  const double y = g.portals[0].at(kFloor1, r.crossing[0]).y();
  EXPECT_GE(y, -0.4 - 1e-12);
  EXPECT_LE(y, 0.3 + 1e-12);
  EXPECT_NEAR(polyline_length(r.polyline_B), r.length, 1e-12);
  EXPECT_NEAR(route_length(g, a, b, r.portals).length, 2.85, 1e-12);
}

// Floor 1 to floor 2: through the cylinder 0.5 + 2.1 + 0.9 = 3.5; without
// it over the +Y wall 0.7 + 0.5 + 2 + 0.4 = 3.6 (the +X wall: 4.4).
TEST(HarnessRouting, TheShortestSequenceOfPortalsIsFound) {
  const ConnectorPoint a{kFloor1, V(0.2, 0.3, 0)}, c{kFloor2, V(-0.3, 0.6, 2)};
  const HarnessGeometry g = box_geometry();
  const Route through = shortest_route(g, a, c);
  EXPECT_NEAR(through.length, 3.5, 1e-12);
  ASSERT_EQ(through.portals.size(), 1u);
  EXPECT_EQ(g.portals[through.portals[0]].name, "cylinder");
  EXPECT_NEAR(polyline_length(through.polyline_B), through.length - 0.1, 1e-12);  // the extra is no segment
  const HarnessGeometry closed = box_geometry(false);
  const Route around = shortest_route(closed, a, c);
  EXPECT_NEAR(around.length, 3.6, 1e-12);
  ASSERT_EQ(around.portals.size(), 2u);
  EXPECT_EQ(closed.portals[around.portals[0]].name, "floor1/wall+Y");
  const std::vector<int> via_x{portal_named(closed, "floor1/wall+X"), portal_named(closed, "wall+X/floor2")};
  EXPECT_NEAR(route_length(closed, a, c, via_x).length, 4.4, 1e-12);
  // Over the corner: floor 1 -> +X wall -> corner -> +Y wall -> floor 2.
  const std::vector<int> corner{0, 4, 3};
  EXPECT_NEAR(route_length(closed, a, c, corner).length, sampled_chain(closed, a, c, corner, 40), 1e-9);
}

TEST(HarnessRouting, FacesNoPortalJoinsAndWrongSequencesAreErrors) {
  HarnessGeometry g = box_geometry();
  g.faces.push_back({"antenna", V(0, 0, 5), V::UnitX(), V::UnitY(), {1, 1}});
  const ConnectorPoint a{kFloor1, V(0, 0, 0)}, far{4, V(0, 0, 5)};
  EXPECT_THROW(shortest_route(g, a, far), HarnessRoutingError);
  const ConnectorPoint c{kFloor2, V(0, 0, 2)};
  EXPECT_THROW(route_length(g, a, c, {1}), HarnessRoutingError);   // wall+X/floor2 does not touch floor 1
  EXPECT_THROW(route_length(g, a, c, {0}), HarnessRoutingError);   // ends on the wall, not on floor 2
}

// Random connectors on the floors and walls, every sequence of up to three
// portals: the dynamic programme against the sampled chain (an independent
// route; exact <= sampled, within the grid's resolution).
TEST(HarnessRouting, TheCrossingsAreTheBestOverASampledChain) {
  const HarnessGeometry g = box_geometry();
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> x(-0.95, 0.95), z(0.05, 1.95), h(0, 0.2);
  const std::vector<std::pair<std::vector<int>, std::pair<int, int>>> chains{
      {{0}, {kFloor1, kWallX}}, {{0, 1}, {kFloor1, kFloor2}}, {{2, 3}, {kFloor1, kFloor2}},
      {{0, 4}, {kFloor1, kWallY}}, {{0, 4, 3}, {kFloor1, kFloor2}}, {{5}, {kFloor1, kFloor2}}};
  const auto point_on = [&](int face) {
    switch (face) {
      case kFloor1: return V(x(rng), x(rng), h(rng));
      case kFloor2: return V(x(rng), x(rng), 2 - h(rng));
      case kWallX: return V(1 - h(rng), x(rng), z(rng));
      default: return V(x(rng), 1 - h(rng), z(rng));
    }
  };
  for (int trial = 0; trial < 20; ++trial)
    for (const auto& [portals, faces] : chains) {
      const ConnectorPoint a{faces.first, point_on(faces.first)}, b{faces.second, point_on(faces.second)};
      const double exact = route_length(g, a, b, portals).length;
      const int n = portals.size() == 3 ? 50 : 400;
      const double sampled = sampled_chain(g, a, b, portals, n);
      EXPECT_LE(exact, sampled + 1e-12) << trial;
      EXPECT_GE(exact, sampled - 4.0 * portals.size() / n) << trial;  // each crossing within 2 m / n of the sampled
      const Route best = shortest_route(g, a, b);
      EXPECT_LE(best.length, exact + 1e-12) << trial;
    }
}

// ∂length/∂(connector) against central differences where the length is
// smooth (no coordinate tie), and the smooth length's gradient everywhere.
TEST(HarnessRouting, GradientsMatchFiniteDifferences) {
  const HarnessGeometry g = box_geometry();
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> x(-0.9, 0.9), z(0.1, 1.9);
  for (int trial = 0; trial < 20; ++trial) {
    ConnectorPoint a{kFloor1, V(x(rng), x(rng), 0.07)}, b{kWallX, V(0.9, x(rng), z(rng))};
    const std::vector<int> chain{0};
    const RouteLength r = route_length(g, a, b, chain);
    const RouteLength s = smooth_route_length(g, a, b, chain, 0.01);
    EXPECT_LE(std::abs(s.length - r.length), 7 * 0.01) << trial;  // each |x| moves by at most δ
    EXPECT_GE(r.length, s.length - 1e-12) << trial;  // sqrt(x² + δ²) − δ <= |x|
    for (int k = 0; k < 3; ++k) {
      const double step = 1e-6;
      const auto length_at = [&](double da, double db, bool smooth) {
        ConnectorPoint pa = a, pb = b;
        pa.point_B[k] += da;
        pb.point_B[k] += db;
        return smooth ? smooth_route_length(g, pa, pb, chain, 0.01).length : route_length(g, pa, pb, chain).length;
      };
      EXPECT_NEAR(r.d_from[k], (length_at(step, 0, false) - length_at(-step, 0, false)) / (2 * step), 1e-6) << trial;
      EXPECT_NEAR(r.d_to[k], (length_at(0, step, false) - length_at(0, -step, false)) / (2 * step), 1e-6) << trial;
      EXPECT_NEAR(s.d_from[k], (length_at(step, 0, true) - length_at(-step, 0, true)) / (2 * step), 1e-6) << trial;
      EXPECT_NEAR(s.d_to[k], (length_at(0, step, true) - length_at(0, -step, true)) / (2 * step), 1e-6) << trial;
    }
  }
}

// Two crossings coupled on the wall (floor 1 -> wall -> floor 2): the
// smooth length's crossings are found by coordinate descent; its gradient
// still matches finite differences.
TEST(HarnessRouting, TheSmoothLengthOfATwoPortalChainHasItsGradient) {
  const HarnessGeometry g = box_geometry();
  const ConnectorPoint a{kFloor1, V(0.2, 0.3, 0.05)}, b{kFloor2, V(-0.4, -0.6, 1.9)};
  const std::vector<int> chain{0, 1};
  const RouteLength s = smooth_route_length(g, a, b, chain, 0.02);
  EXPECT_NEAR(s.length, route_length(g, a, b, chain).length, 9 * 0.02);
  for (int k = 0; k < 3; ++k) {
    const double step = 1e-6;
    ConnectorPoint plus = a, minus = a;
    plus.point_B[k] += step;
    minus.point_B[k] -= step;
    const double fd = (smooth_route_length(g, plus, b, chain, 0.02).length -
                       smooth_route_length(g, minus, b, chain, 0.02).length) / (2 * step);
    EXPECT_NEAR(s.d_from[k], fd, 1e-6) << k;
  }
}
