#include "satlayout/harness/harness.hpp"

#include "satlayout/core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "box_geometry.hpp"

using namespace satlayout;
using namespace satlayout::harness;
using namespace satlayout::harness::testing;
using V = Eigen::Vector3d;

namespace {

HarnessSpec spec() {
  HarnessSpec s;
  s.routing_factor = 1.3;
  s.connections.push_back({"PCU", "BAT", ConnectionType::power, 0.4});
  s.connections.push_back({"OBC", "PCU", ConnectionType::data, 0.036, 4, 0.009});
  s.connections.push_back({"OBC", "BAT", ConnectionType::data, 0.02});
  return s;
}

std::map<std::string, ConnectorPoint> connectors() {
  return {{"PCU", {kFloor1, V(0.2, 0.3, 0.1)}}, {"BAT", {kWallX, V(0.95, -0.4, 1.2)}},
          {"OBC", {kFloor2, V(-0.3, 0.6, 1.9)}}};
}

}  // namespace

// mass = routing factor x shortest run x linear mass; lines x mass per line.
TEST(Harness, TheBudgetIsFactorTimesLengthTimesLinearMass) {
  const HarnessGeometry g = box_geometry();
  const HarnessBudget b = harness_budget(spec(), g, connectors());
  ASSERT_EQ(b.connections.size(), 3u);
  EXPECT_NEAR(b.connections[0].route.length, 2.85, 1e-12);  // the L-shaped run of the routing test
  EXPECT_NEAR(b.connections[0].routed_length, 1.3 * 2.85, 1e-12);
  EXPECT_NEAR(b.connections[0].mass, 0.4 * 1.3 * 2.85, 1e-12);
  // OBC (hanging 0.1 below floor 2) to PCU (0.1 above floor 1) through the cylinder: 0.1 + 0.9 + 2.1 + 0.5 + 0.1.
  EXPECT_NEAR(b.connections[1].route.length, 3.7, 1e-12);
  EXPECT_NEAR(b.connections[1].mass, 4 * 0.009 * 1.3 * 3.7, 1e-12);
  double mass = 0, length = 0;
  for (const auto& c : b.connections) mass += c.mass, length += c.routed_length;
  EXPECT_NEAR(b.mass, mass, 1e-12);
  EXPECT_NEAR(b.routed_length, length, 1e-12);
  EXPECT_NEAR(b.power_mass, b.connections[0].mass, 1e-12);
  EXPECT_NEAR(b.data_mass, b.connections[1].mass + b.connections[2].mass, 1e-12);
  auto missing = connectors();
  missing.erase("BAT");
  EXPECT_THROW(harness_budget(spec(), g, missing), HarnessRoutingError);
}

TEST(Harness, ValidateNamesEveryBrokenRule) {
  HarnessSpec s = spec();
  s.routing_factor = 0.9;
  s.connections[0].to = "PCU";
  s.connections[1].line_mass = 0;
  s.connections[2].linear_mass = -1;
  try {
    validate(s, "harness");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const char* part : {"harness.routing_factor = 0.9: must lie in [1, 3]",
                             "harness.connections[0].to = PCU: must be another unit than `from`",
                             "harness.connections[1].line_mass = 0: must be positive (kg/m)",
                             "harness.connections[2].linear_mass = -1: must be positive (kg/m)"})
      EXPECT_NE(msg.find(part), std::string::npos) << part << "\n" << msg;
  }
}

// The optimiser's term: after plan() its value is the budget's mass, and
// its gradient in every connector matches finite differences (exact
// lengths away from kinks; smooth lengths everywhere).
TEST(Harness, TheMassTermMatchesTheBudgetAndItsGradient) {
  const HarnessGeometry g = box_geometry();
  const auto named = connectors();
  std::vector<ConnectorPoint> points{named.at("PCU"), named.at("BAT"), named.at("OBC")};
  HarnessMassTerm term(spec(), g, {{0, 1}, {2, 0}, {2, 1}});
  term.plan(points);
  EXPECT_NEAR(term.evaluate(points, nullptr), harness_budget(spec(), g, named).mass, 1e-12);
  for (const double smoothing : {0.0, 0.01}) {
    std::vector<Eigen::Vector3d> grad;
    term.evaluate(points, &grad, smoothing);
    for (std::size_t i = 0; i < points.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        const double h = 1e-6;
        auto plus = points, minus = points;
        plus[i].point_B[k] += h;
        minus[i].point_B[k] -= h;
        const double fd = (term.evaluate(plus, nullptr, smoothing) - term.evaluate(minus, nullptr, smoothing)) / (2 * h);
        EXPECT_NEAR(grad[i][k], fd, 1e-6) << smoothing << " connector " << i << " axis " << k;
      }
  }
}
