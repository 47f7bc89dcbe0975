#include "satlayout/thermal/thermal_network.hpp"

#include "satlayout/core/error.hpp"
#include "satlayout/thermal/solar_input.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace satlayout;
using namespace satlayout::thermal;

namespace {

constexpr double kSigma = 5.670374419e-8;

// A unit of dissipation q conducting through g to a panel that radiates to space through εA.
ThermalNetwork two_nodes(double g, double eps_area, double space) {
  ThermalNetwork n;
  n.space_temperature = space;
  const int unit = n.add_node("unit", NodeKind::unit), panel = n.add_node("panel", NodeKind::panel);
  n.conductors.push_back({unit, panel, g});
  n.space.push_back({panel, eps_area});
  return n;
}

// A random connected network: a chain of conductors plus random extra
// conductors and radiative links, a few nodes radiating to space.
ThermalNetwork random_network(std::mt19937& rng, int size) {
  std::uniform_real_distribution<double> g(0.1, 20), area(0.01, 2);
  std::uniform_int_distribution<int> node(0, size - 1);
  ThermalNetwork n;
  for (int i = 0; i < size; ++i) n.add_node("n" + std::to_string(i), i % 7 == 0 ? NodeKind::panel : NodeKind::unit);
  for (int i = 1; i < size; ++i) n.conductors.push_back({i - 1, i, g(rng)});
  for (int k = 0; k < size; ++k) {
    const int a = node(rng), b = node(rng);
    if (a == b) continue;
    if (k % 2) n.conductors.push_back({a, b, g(rng)});
    else n.radiative.push_back({a, b, area(rng)});
  }
  for (int i = 0; i < size; i += 7) n.space.push_back({i, area(rng)});
  return n;
}

std::string error_of(const ThermalNetwork& n, const Eigen::VectorXd& q, SolveOptions o = {}) {
  try {
    solve_network(n, q, o);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// T_panel = (Q / (ε σ A))^¼, T_unit = T_panel + Q / G.
TEST(ThermalNetwork, TwoNodesMatchTheClosedForm) {
  const double q = 120, g = 4, eps_area = 0.8 * 1.5;
  const auto n = two_nodes(g, eps_area, 0);
  const NetworkSolution s = solve_network(n, Eigen::Vector2d(q, 0));
  const double panel = std::pow(q / (kSigma * eps_area), 0.25);
  EXPECT_NEAR(s.temperature[1], panel, 1e-12 * panel);
  EXPECT_NEAR(s.temperature[0], panel + q / g, 1e-12 * panel);
  // One radiating node: the start (radiation linearised about the mean
  // radiating temperature) is already the solution.
  EXPECT_LE(s.iterations, 1);
  // With the sink at 3 K: σ εA (T⁴ − 3⁴) = Q.
  const auto warm = two_nodes(g, eps_area, 3);
  const NetworkSolution w = solve_network(warm, Eigen::Vector2d(q, 0));
  const double panel3 = std::pow(q / (kSigma * eps_area) + 81, 0.25);
  EXPECT_NEAR(w.temperature[1], panel3, 1e-12 * panel3);
  EXPECT_NEAR(w.to_space[1], q, 1e-9 * q);
}

// A node radiating only to another that radiates to space:
// T_b = (Q/(σ εA_b))^¼, T_a = (Q/(σ εAF) + T_b⁴)^¼.
TEST(ThermalNetwork, ARadiativeLinkMatchesItsClosedForm) {
  ThermalNetwork n;
  n.space_temperature = 0;
  const int a = n.add_node("a", NodeKind::unit), b = n.add_node("b", NodeKind::panel);
  n.radiative.push_back({a, b, 0.05});
  n.space.push_back({b, 2.0});
  const NetworkSolution s = solve_network(n, Eigen::Vector2d(30, 0));
  const double tb = std::pow(30 / (kSigma * 2.0), 0.25), ta = std::pow(30 / (kSigma * 0.05) + std::pow(tb, 4), 0.25);
  EXPECT_NEAR(s.temperature[b], tb, 1e-12 * tb);
  EXPECT_NEAR(s.temperature[a], ta, 1e-12 * ta);
  EXPECT_GT(s.iterations, 0);  // node a is far from the linearisation: Newton works
  EXPECT_LT(s.iterations, 20);
}

// Σ loads = Σ radiated to space (to 1e-9 relative), every node's balance
// closed, and the dense and sparse solvers agree.
TEST(ThermalNetwork, EnergyBalancesAndTheSolversAgree) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> load(0, 80);
  for (int trial = 0; trial < 10; ++trial) {
    const auto n = random_network(rng, 40);
    Eigen::VectorXd q(40);
    for (auto& x : q) x = trial % 3 == 0 ? 0.0 : load(rng);
    q[3] = 50;
    SolveOptions dense, sparse;
    dense.solver = LinearSolver::dense;
    sparse.solver = LinearSolver::sparse;
    const NetworkSolution a = solve_network(n, q, dense), b = solve_network(n, q, sparse);
    EXPECT_FALSE(a.sparse);
    EXPECT_TRUE(b.sparse);
    EXPECT_NEAR(a.total_to_space, a.total_load, 1e-9 * a.total_load) << trial;
    EXPECT_NEAR(a.total_load, q.sum(), 1e-12 * q.sum());
    EXPECT_LE((a.temperature - b.temperature).cwiseAbs().maxCoeff(), 1e-9) << trial;
    for (int i = 0; i < 40; ++i) {
      double net = q[i] + heat_from_neighbours(n, a.temperature, i) - a.to_space[i];
      EXPECT_NEAR(net, 0, 1e-9 * a.total_load) << trial << " node " << i;
    }
  }
}

// 301 nodes in a chain, the last radiating: automatic picks the sparse LU,
// and T_i = T_end + Σ_{k >= i} (heat through conductor k) / G.
TEST(ThermalNetwork, ALargeChainIsSolvedSparseAndMatchesItsClosedForm) {
  ThermalNetwork n;
  const int size = 301;
  for (int i = 0; i < size; ++i) n.add_node("c" + std::to_string(i), NodeKind::other);
  for (int i = 1; i < size; ++i) n.conductors.push_back({i - 1, i, 50.0});
  n.space.push_back({size - 1, 3.0});
  n.space_temperature = 0;
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(size, 1.0);
  const NetworkSolution s = solve_network(n, q);
  EXPECT_TRUE(s.sparse);
  const double end = std::pow(size / (kSigma * 3.0), 0.25);
  EXPECT_NEAR(s.temperature[size - 1], end, 1e-10 * end);
  // Conductor i-1 -> i carries the loads of nodes 0 .. i-1: i W.
  double expected = end;
  for (int i = size - 1; i > 0; --i) expected += i / 50.0;
  EXPECT_NEAR(s.temperature[0], expected, 1e-9 * expected);
}

TEST(ThermalNetwork, NoLoadLeavesEverythingAtTheSink) {
  const auto n = two_nodes(1, 1, 3);
  const NetworkSolution s = solve_network(n, Eigen::Vector2d::Zero());
  EXPECT_EQ(s.temperature, Eigen::Vector2d(3, 3));
  EXPECT_EQ(s.iterations, 0);
}

TEST(ThermalNetwork, IllPosedAndUnconvergedNetworksAreNamed) {
  auto n = two_nodes(1, 1, 3);
  const int lost = n.add_node("lost_unit", NodeKind::unit);
  const int other = n.add_node("its_bracket", NodeKind::plate);
  n.conductors.push_back({lost, other, 2.0});
  const std::string msg = error_of(n, Eigen::Vector4d(1, 0, 5, 0));
  EXPECT_NE(msg.find("node(s) lost_unit, its_bracket have no path to space"), std::string::npos) << msg;
  ASSERT_EQ(floating_parts(n).size(), 1u);
  SolveOptions once;
  once.max_iterations = 1;
  once.tolerance = 1e-15;
  ThermalNetwork stiff;  // a node radiating through a small link: far from the linearised start
  stiff.space_temperature = 0;
  stiff.add_node("hot_unit", NodeKind::unit), stiff.add_node("panel", NodeKind::panel);
  stiff.radiative.push_back({0, 1, 1e-3});
  stiff.space.push_back({1, 2.0});
  const std::string slow = error_of(stiff, Eigen::Vector2d(1000, 0), once);
  EXPECT_NE(slow.find("Newton did not converge in 1 iterations"), std::string::npos) << slow;
  auto bad = two_nodes(-1, 1, 3);
  bad.radiative.push_back({0, 0, 1});
  const std::string rules = error_of(bad, Eigen::Vector2d(1, -2));
  EXPECT_NE(rules.find("conductors[0].conductance = -1: must be positive (W/K)"), std::string::npos) << rules;
  EXPECT_NE(rules.find("radiative[0] = [0, 0]: must join two different nodes"), std::string::npos) << rules;
  const std::string loads = error_of(two_nodes(1, 1, 3), Eigen::Vector2d(1, -2));
  EXPECT_NE(loads.find("load[1] = -2: must be finite and not negative (W)"), std::string::npos) << loads;
}
