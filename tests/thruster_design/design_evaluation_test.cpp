// Objective terms and constraints against hand-derived values on study T's
// reference configuration, and the penalty ordering.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <fmt/format.h>

#include "../support/fired_demands.hpp"
#include "design_test_support.hpp"
#include "satlayout/thruster_design/design_evaluation.hpp"
#include "satlayout/thruster_design/design_problem.hpp"
#include "satlayout/thruster_design/design_reader.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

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

using thrusters::MinOnTimePolicy;

// The hand case: the reference and the one demand (5, m_y, 0) N*m. Its
// minimum-norm allocation is T2 = T4 = 2.5 N (+X, 50 ms each) and T5 = m_y N
// (+Y, m_y t_s / F_max: 2 ms for m_y = 0.1, below t_min = 3 ms); T5 is the
// only thruster with a +Y torque.
DesignSpec hand_case(Objective o, MinOnTimePolicy p, double m_y = 0.1) {
  auto spec = satlayout::testing::study_t_spec();
  spec.demands = {Eigen::Vector3d(5, m_y, 0)};
  spec.objective = o;
  spec.min_on_time = p;
  return spec;
}

thrusters::ThrusterConfig with_min_on_time(thrusters::ThrusterConfig c, double t_min) {
  for (auto& t : c.thrusters) t.min_on_time = t_min;
  return c;
}

const ConstraintCheck* find_constraint(const DesignEvaluation& e, const std::string& name) {
  for (const auto& c : e.constraints)
    if (c.name == name) return &c;
  return nullptr;
}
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
  EXPECT_TRUE(e.feasible);  // study objective: every demand attained, geometry (and plumes: none here)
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

TEST(DesignEvaluation, FiguresOfMeritAreThoseOfTheFiredPulses) {
  // Fired error, on-time and fuel of the hand case, per policy, by hand: drop and
  // carry (nothing owed at the start) fire T2 and T4 only and miss 0.1 N*m of +Y;
  // round_up fires T5 for 3 ms, 0.15 N*m, 0.05 too much; reallocate finds no
  // other +Y thruster and fires what drop fires.
  struct Case {
    MinOnTimePolicy policy;
    double error, on_time;
  };
  for (const Case& k : {Case{MinOnTimePolicy::drop, 0.1, 0.1}, Case{MinOnTimePolicy::round_up, 0.05, 0.103},
                        Case{MinOnTimePolicy::carry, 0.1, 0.1}, Case{MinOnTimePolicy::reallocate, 0.1, 0.1}}) {
    const std::string policy(enum_name(k.policy));
    auto spec = hand_case(Objective::fuel, k.policy);
    const auto e = evaluate_design(spec, reference(spec), true);
    EXPECT_NEAR(e.error, k.error, 1e-12) << policy;
    EXPECT_NEAR(e.per_com[0].demand_error[0], k.error, 1e-12) << policy;
    EXPECT_NEAR(e.total_on_time, k.on_time, 1e-14) << policy;
    EXPECT_NEAR(e.fuel, 3.5e-3 * k.on_time, 1e-15) << policy;
    // The allocation itself is exact; its on-time is 50 + 50 + 2 ms.
    EXPECT_LE(e.commanded_error, 1e-12) << policy;
    EXPECT_NEAR(e.commanded_on_time, 0.102, 1e-14) << policy;
    // The demand constraint judges the fired error and shows the commanded one beside it.
    const auto* c = find_constraint(e, "demand 1 attained (fired error)");
    ASSERT_NE(c, nullptr) << policy;
    EXPECT_NEAR(c->value, k.error, 1e-12) << policy;
    EXPECT_LE(c->commanded_value, 1e-12) << policy;
    EXPECT_FALSE(c->satisfied) << policy;
    EXPECT_FALSE(e.feasible) << policy;
    EXPECT_DOUBLE_EQ(e.objectives[0], e.total_on_time + infeasible_offset(spec) + e.violation) << policy;
    // Study T's fitness on the same fired terms; a missed demand makes it infeasible there too.
    spec.objective = Objective::study;
    const auto s = evaluate_design(spec, reference(spec), true);
    EXPECT_NEAR(s.study_fitness, 100 * k.error - 99 * kReferenceEmin + 12 * k.on_time, 1e-10) << policy;
    EXPECT_FALSE(s.feasible) << policy;
    EXPECT_DOUBLE_EQ(s.objectives[0], s.study_fitness + infeasible_offset(spec) + s.violation) << policy;
  }
}

TEST(DesignEvaluation, PulsesJustBelowTheMinimumNeverScoreBetterThanTheSamePulsesFired) {
  // T5's commanded pulse is 3 ms (m_y = 0.15 N*m). "below": every t_min is
  // 3 ms (1 + eta), so the pulse sits just below it; "fired": 3 ms (1 - eta),
  // the same design with that pulse fired as commanded.
  for (double eta : {1e-9, 1e-6, 1e-3, 0.1})
    for (auto p : {MinOnTimePolicy::drop, MinOnTimePolicy::round_up, MinOnTimePolicy::carry, MinOnTimePolicy::reallocate})
      for (auto o : {Objective::study, Objective::fuel, Objective::pareto}) {
        const auto spec = hand_case(o, p, 0.15);
        const auto below = evaluate_design(spec, with_min_on_time(reference(spec), 0.003 * (1 + eta)), true);
        const auto fired = evaluate_design(spec, with_min_on_time(reference(spec), 0.003 * (1 - eta)), true);
        const std::string what = fmt::format("eta {} {} {}", eta, enum_name(p), enum_name(o));
        EXPECT_LE(fired.error, 1e-12) << what;
        ASSERT_EQ(below.objectives.size(), fired.objectives.size());
        for (std::size_t k = 0; k < below.objectives.size(); ++k)
          EXPECT_GE(below.objectives[k], fired.objectives[k]) << what << " objective " << k;
        if (p != MinOnTimePolicy::round_up) {
          EXPECT_NEAR(below.error, 0.15, 1e-12) << what;  // the dropped pulse is missed whole
          EXPECT_GT(below.objectives[0], fired.objectives[0]) << what;
        }
      }
}

TEST(DesignEvaluation, TheDesignThatGamedTheCommandedErrorScoresWorseThanItsPulsesFired) {
  auto spec = satlayout::testing::study_t_spec();
  spec.min_on_time = MinOnTimePolicy::drop;  // the policy it was optimised under
  const auto gamed = in_design_context(
      spec, thrusters::read_thruster_config_file(std::string(SATLAYOUT_SOURCE_DIR) +
                                                 "/tests/thruster_design/data/gamed-study-t.yaml"));
  const auto g = evaluate_design(spec, gamed, true);
  const auto f = evaluate_design(spec, with_min_on_time(gamed, 0), true);  // every commanded pulse fired
  // The exploit: the allocation is exact and the dropped pulses save on-time, so the
  // former figure (commanded error, fired on-time) rated it better than firing them.
  EXPECT_LE(g.commanded_error, 1e-12);
  EXPECT_LT(g.total_on_time, f.total_on_time);
  const double former = 100 * g.commanded_error - 99 * g.e_min + 12 * g.total_on_time;
  EXPECT_LT(former, f.study_fitness);
  // The fired figure: 13 of the 14 demands missed, +X by 0.33 N*m.
  int missed = 0;
  for (double err : g.per_com[0].demand_error) missed += err > spec.constraints.demand_tolerance ? 1 : 0;
  EXPECT_EQ(missed, 13);
  EXPECT_NEAR(g.per_com[0].demand_error[0], 0.3291, 1e-4);
  EXPECT_LE(f.error, 1e-9);
  EXPECT_GT(g.objectives[0], f.objectives[0] + 100 * 0.3);
  auto fuel = spec;
  fuel.objective = Objective::fuel;
  EXPECT_FALSE(evaluate_design(fuel, gamed, false).feasible);
  EXPECT_TRUE(evaluate_design(fuel, with_min_on_time(gamed, 0), false).feasible);
}

// The 12-thruster design of `satlayout design examples/geo-comsat.yaml`
// before issue 35 (tests/thruster_design/data/gamed-geo-comsat-12*.yaml, the
// written best.yaml and the stage input it was optimised on): its
// requirement table said every demand "attained" on the commanded error.
// Judged now on the fired pulses, each demand's row has the fired error that
// `thrusters allocate` reports from the file (an independent path), fails
// where that misses (5 of 14 at each of the 5 CoMs, by up to 0.22 N*m), and
// carries the commanded error (exact) beside it.
TEST(DesignEvaluation, TheFormerGeoComsatDesignFailsTheDemandsItMissesAfterFiring) {
  const std::string data = std::string(SATLAYOUT_SOURCE_DIR) + "/tests/thruster_design/data/";
  const auto spec = read_design_spec_file(data + "gamed-geo-comsat-12-design.yaml");
  ASSERT_EQ(spec.min_on_time, MinOnTimePolicy::drop);
  ASSERT_EQ(spec.demands.size(), 14u);
  const auto e = evaluate_design(spec, thrusters::read_thruster_config_file(data + "gamed-geo-comsat-12.yaml"), true);
  const int coms = static_cast<int>(e.per_com.size());
  ASSERT_EQ(coms, 5);
  const auto cli = satlayout::testing::check_fired_demands(data + "gamed-geo-comsat-12.yaml",
                                                           satlayout::testing::axes_and_diagonals(5), "redistributed",
                                                           "drop", coms, spec.constraints.demand_tolerance);
  EXPECT_EQ(cli.missed, 5 * coms) << cli.failures;
  EXPECT_NEAR(cli.worst, 0.218, 0.001);
  int rows = 0, failed = 0;
  for (const auto& c : e.constraints) {
    int k = 0;
    if (std::sscanf(c.name.c_str(), "demand %d attained (fired error)", &k) != 1) continue;
    ++rows;
    const double fired = cli.fired_error[static_cast<std::size_t>(c.com * 14 + k - 1)];
    EXPECT_NEAR(c.value, fired, 1e-9) << c.name << " CoM " << c.com;
    EXPECT_EQ(c.satisfied, fired <= spec.constraints.demand_tolerance) << c.name << " CoM " << c.com;
    EXPECT_LE(c.commanded_value, 1e-12) << c.name << " CoM " << c.com;  // the allocation itself is exact
    failed += c.satisfied ? 0 : 1;
  }
  EXPECT_EQ(rows, 14 * coms);
  EXPECT_EQ(failed, 5 * coms);
  EXPECT_FALSE(e.feasible);
  EXPECT_LE(e.commanded_error, 1e-12);
  // The design's error: the worst CoM's sum over its demands of the fired error.
  double worst_sum = 0;
  for (int com = 0; com < coms; ++com) {
    double sum = 0;
    for (int k = 0; k < 14; ++k) sum += cli.fired_error[static_cast<std::size_t>(com * 14 + k)];
    worst_sum = std::max(worst_sum, sum);
  }
  EXPECT_NEAR(e.error, worst_sum, 1e-9);
}
