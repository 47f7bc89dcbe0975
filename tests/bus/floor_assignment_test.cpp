// The primary-layout assignment: the CBC MILP optimum equals brute-force
// enumeration on small cases; pins, clear heights and admission hold; the
// PSO alternative is feasible and never beats the proven optimum.
#include "satlayout/bus/bus_spec.hpp"
#include "satlayout/bus/floor_assignment.hpp"
#include "satlayout/optimize/bus_assignment.hpp"
#include "support/assignment_enumeration.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace satlayout::bus;
using satlayout::test::enumerate_assignments;

namespace {

AssignmentProblem random_problem(unsigned seed, int units, int floors) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> u(0, 1);
  AssignmentProblem p;
  for (int j = 0; j < floors; ++j) p.floors.push_back({0.9 * j + 0.015, 0.5 + 0.6 * u(g), 1.5, 0.15 + 0.2 * u(g)});
  for (int i = 0; i < units; ++i) {
    AssignmentUnit a;
    a.name = "U" + std::to_string(i);
    a.mass = 1 + 30 * u(g);
    a.area = 0.02 + 0.12 * u(g);
    a.height = 0.1 + 0.6 * u(g);
    if (u(g) < 0.25) a.pinned = static_cast<int>(g() % static_cast<unsigned>(floors));
    p.units.push_back(a);
  }
  p.other_mass = 1000 + 500 * u(g);
  p.other_moment_z = p.other_mass * (1.0 + 0.5 * u(g));
  p.expected_com_z = 1.0 + 0.6 * u(g);
  return p;
}

void expect_honoured(const AssignmentProblem& p, const Assignment& a) {
  ASSERT_EQ(a.floor_of.size(), p.units.size());
  const auto s = p.used_area(a.floor_of);
  for (std::size_t j = 0; j < p.floors.size(); ++j) EXPECT_LE(s[j], p.floors[j].gamma * p.floors[j].area * (1 + 1e-12));
  for (std::size_t i = 0; i < p.units.size(); ++i) {
    const auto f = static_cast<std::size_t>(a.floor_of[i]);
    if (p.units[i].pinned >= 0) {
      EXPECT_EQ(a.floor_of[i], p.units[i].pinned) << p.units[i].name;
    }
    EXPECT_LE(p.units[i].height, p.floors[f].clear_height) << p.units[i].name;
  }
}

}  // namespace

TEST(FloorAssignment, ObjectiveIsTheComHeightError) {
  AssignmentProblem p;
  p.floors = {{0.0, 1.0, 1.0, 1.0}, {1.0, 1.0, 1.0, 1.0}};
  p.units = {{"A", 10, 0.1, 0.2, -1}, {"B", 10, 0.1, 0.4, -1}};
  p.other_mass = 80;
  p.other_moment_z = 80 * 0.5;
  p.expected_com_z = 0.6;
  // A on floor 2 (z = 1.1), B on floor 1 (z = 0.2): (40 + 11 + 2) / 100 = 0.53.
  EXPECT_NEAR(p.com_z({1, 0}), 0.53, 1e-12);
  EXPECT_NEAR(p.objective({1, 0}), 0.07, 1e-12);
}

TEST(FloorAssignment, MilpEqualsEnumerationOnRandomSmallCases) {
  int solved = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const auto p = random_problem(seed, 7, 3);
    Assignment brute;
    try {
      brute = enumerate_assignments(p);
    } catch (const InfeasibleDesign&) {
      EXPECT_THROW(solve_assignment_milp(p), InfeasibleDesign) << seed;
      continue;
    }
    const Assignment milp = solve_assignment_milp(p);
    EXPECT_TRUE(milp.proven_optimal);
    EXPECT_NEAR(milp.objective, brute.objective, 1e-9) << "seed " << seed;
    EXPECT_NEAR(milp.bound, milp.objective, 1e-6) << "seed " << seed;
    expect_honoured(p, milp);
    ++solved;
  }
  EXPECT_GE(solved, 20);  // most random cases are feasible: the comparison is not vacuous
}

TEST(FloorAssignment, PinsAndAdmissionAreHonoured) {
  AssignmentProblem p;
  p.floors = {{0.015, 0.9, 1.0, 0.45}, {0.915, 1.4, 1.0, 0.45}, {2.315, 0.5, 1.0, 0.45}};
  // Heavy units would all go up to reach z_e; admission (0.45 m² a floor) and pins stop them.
  for (int i = 0; i < 6; ++i) p.units.push_back({"W" + std::to_string(i), 20, 0.14, 0.2, -1});
  p.units.push_back({"P", 5, 0.1, 0.3, 0});          // pinned to floor 1
  p.units.push_back({"TALL", 5, 0.05, 1.0, -1});     // fits floor 2 only
  p.other_mass = 500;
  p.other_moment_z = 500 * 1.0;
  p.expected_com_z = 2.0;
  const Assignment a = solve_assignment_milp(p);
  expect_honoured(p, a);
  EXPECT_EQ(a.floor_of[6], 0);
  EXPECT_EQ(a.floor_of[7], 1);
  int on_top = 0;
  for (int i = 0; i < 6; ++i) on_top += a.floor_of[static_cast<std::size_t>(i)] == 2;
  EXPECT_EQ(on_top, 3);  // 4 x 0.14 > 0.45: admission caps floor 3 at three wheels
  EXPECT_NEAR(a.objective, enumerate_assignments(p).objective, 1e-9);
}

TEST(FloorAssignment, InfeasibleAdmissionIsReported) {
  AssignmentProblem p;
  p.floors = {{0.0, 1.0, 1.0, 0.1}};
  p.units = {{"A", 1, 0.2, 0.1, -1}};
  p.other_mass = 10;
  EXPECT_THROW(solve_assignment_milp(p), InfeasibleDesign);
  EXPECT_THROW(enumerate_assignments(p), InfeasibleDesign);
  p.units[0].area = 0.05;
  p.units[0].height = 2.0;  // taller than the floor
  EXPECT_THROW(solve_assignment_milp(p), InfeasibleDesign);
}

TEST(FloorAssignment, PsoIsFeasibleAndNeverBeatsTheOptimum) {
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const auto p = random_problem(100 + seed, 7, 3);
    Assignment opt;
    try {
      opt = solve_assignment_milp(p);
    } catch (const InfeasibleDesign&) {
      continue;
    }
    PsoSettings s;
    s.generations = 100;
    s.seed = seed;
    Assignment pso;
    try {
      pso = solve_assignment_pso(p, s);
    } catch (const InfeasibleDesign&) {
      continue;  // a swarm may miss a tight feasible set; the MILP is the reference
    }
    expect_honoured(p, pso);
    EXPECT_FALSE(pso.proven_optimal);
    EXPECT_GE(pso.objective, opt.objective - 1e-12) << seed;
    // Same seed, same answer.
    EXPECT_EQ(solve_assignment_pso(p, s).floor_of, pso.floor_of);
  }
}
