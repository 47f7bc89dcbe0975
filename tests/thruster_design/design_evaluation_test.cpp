// Objective terms and constraints against hand-derived values on study T's
// reference configuration, and the penalty ordering.
#include <gtest/gtest.h>

#include <cmath>

#include "design_test_support.hpp"
#include "satlayout/thruster_design/design_evaluation.hpp"
#include "satlayout/thruster_design/design_problem.hpp"

using namespace satlayout;
using namespace satlayout::thruster_design;

namespace {
// Reference set, 14 demands of m = 5 N*m, redistributed (minimum-norm):
// each axis demand costs sum F = m (X, Z: two thrusters at m/2; Y: T5 or T6
// at m), each diagonal 2 m / sqrt 3 (one corner thruster and T5/T6 at m/sqrt 3).
// On-time sum F t_s / F_max.
constexpr double kM = 5, kTs = 0.2, kFmax = 10;
const double kReferenceOnTime = (6 * kM + 8 * 2 * kM / std::sqrt(3.0)) * kTs / kFmax;
const double kReferenceEmin = kFmax * std::sqrt(2.0) * 0.003 / (kTs * 600);

thrusters::ThrusterConfig reference(const DesignSpec& spec) { return in_design_context(spec, spec.reference); }
}  // namespace

TEST(DesignEvaluation, ReferenceTermsMatchHandDerivation) {
  const auto spec = satlayout::testing::study_t_spec();
  const auto e = evaluate_design(spec, reference(spec), true);
  ASSERT_EQ(e.per_com.size(), 1u);
  EXPECT_NEAR(e.error, 0, 1e-9);
  EXPECT_NEAR(e.total_on_time, kReferenceOnTime, 1e-12);
  EXPECT_NEAR(e.e_min, kReferenceEmin, 1e-15);
  EXPECT_NEAR(e.fuel, 3.5e-3 * kReferenceOnTime, 1e-12);
  EXPECT_NEAR(e.study_fitness, 100 * e.error - 99 * kReferenceEmin + 12 * kReferenceOnTime, 1e-9);
  EXPECT_TRUE(e.per_com[0].positive_spanning);
  EXPECT_EQ(e.per_com[0].failures_breaking_spanning, 6);  // no redundancy
  // Per-thruster on-times add up to the total.
  double sum = 0;
  for (double t : e.per_com[0].on_time) sum += t;
  EXPECT_NEAR(sum, e.total_on_time, 1e-12);
  EXPECT_TRUE(e.feasible);  // study objective: only geometry (and plumes: none here)
  ASSERT_EQ(e.objectives.size(), 1u);
  EXPECT_EQ(e.objectives[0], e.study_fitness);
}

TEST(DesignEvaluation, FastPathGivesTheSameObjective) {
  auto spec = satlayout::testing::study_t_spec();
  for (Objective o : {Objective::study, Objective::fuel, Objective::pareto}) {
    spec.objective = o;
    spec.constraints.single_failure_tolerant = true;
    const auto a = evaluate_design(spec, reference(spec), true);
    const auto b = evaluate_design(spec, reference(spec), false);
    EXPECT_EQ(a.objectives, b.objectives);
    EXPECT_EQ(a.feasible, b.feasible);
    EXPECT_TRUE(b.constraints.empty());
  }
}

TEST(DesignEvaluation, FuelConstraintsAndMostViolated) {
  auto spec = satlayout::testing::study_t_spec();
  spec.objective = Objective::fuel;
  spec.constraints.single_failure_tolerant = true;
  const auto e = evaluate_design(spec, reference(spec), true);
  EXPECT_FALSE(e.feasible);  // every single failure breaks spanning
  ASSERT_GE(e.most_violated, 0);
  const auto& worst = e.constraints[static_cast<std::size_t>(e.most_violated)];
  EXPECT_EQ(worst.name, "single failures breaking positive spanning");
  EXPECT_EQ(worst.value, 6);
  EXPECT_EQ(worst.margin, -6);
  EXPECT_GT(e.objectives[0], infeasible_offset(spec));
  // Without the failure requirement the reference meets everything.
  spec.constraints.single_failure_tolerant = false;
  const auto ok = evaluate_design(spec, reference(spec), true);
  EXPECT_TRUE(ok.feasible);
  EXPECT_NEAR(ok.objectives[0], kReferenceOnTime, 1e-12);
  EXPECT_LT(ok.objectives[0], infeasible_offset(spec));
  for (const auto& c : ok.constraints) EXPECT_TRUE(c.satisfied) << c.name;
}

TEST(DesignEvaluation, PlumeOnAnArrayIsAViolation) {
  auto spec = satlayout::testing::study_t_spec();
  // A south array in the XZ plane behind the -Y face: T1..T4 exhaust straight at it.
  thrusters::Appendage south;
  south.name = "south_array";
  south.center_B = {0, -2.5, 0};
  south.half_edge_u_B = {1.5, 0, 0};
  south.half_edge_v_B = {0, 0, 1.5};
  spec.base.appendages = {south};
  const auto ref = reference(spec);
  const auto e = evaluate_design(spec, ref, true);
  EXPECT_FALSE(e.feasible);
  int hits = 0;
  for (const auto& c : e.constraints)
    if (c.name.rfind("plume", 0) == 0 && !c.satisfied) ++hits;
  EXPECT_EQ(hits, 4);  // T5, T6 fire along +-X
}

TEST(DesignEvaluation, SeveralComsWorstIsTheMaximum) {
  auto spec = satlayout::testing::study_t_spec();
  spec.base.com_B = {Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 0.06)};
  const auto ref = reference(spec);
  const auto worst = evaluate_design(spec, ref, true);
  ASSERT_EQ(worst.per_com.size(), 2u);
  EXPECT_EQ(worst.total_on_time, std::max(worst.per_com[0].total_on_time, worst.per_com[1].total_on_time));
  spec.com_aggregate = ComAggregate::mean;
  const auto mean = evaluate_design(spec, ref, true);
  EXPECT_NEAR(mean.total_on_time, 0.5 * (mean.per_com[0].total_on_time + mean.per_com[1].total_on_time), 1e-15);
}

TEST(DesignProblem, SeedsEvaluateToTheReference) {
  const ThrusterDesignProblem p(satlayout::testing::study_t_spec());
  ASSERT_EQ(p.seeds().size(), 1u);
  EXPECT_TRUE(p.seeds()[0].exact);
  const auto f = p.fitness(p.seeds()[0].x);
  const auto direct = evaluate_design(p.spec(), reference(p.spec()), false);
  EXPECT_NEAR(f[0], direct.objectives[0], 1e-9);
}
