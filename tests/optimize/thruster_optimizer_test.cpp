// pagmo's algorithms on the thruster design problem, small budgets: every
// algorithm runs and never loses the seeded reference, a seed reproduces a
// run for any thread count, bad arguments throw, nsga2 returns a
// non-dominated front, the polish never worsens the best.
#include <gtest/gtest.h>

#include <stdexcept>

#include "satlayout/optimize/thruster_optimizer.hpp"
#include "satlayout/optimize/thruster_study.hpp"
#include "satlayout/thruster_design/design_reader.hpp"

using namespace satlayout;
using namespace satlayout::optimize;
using namespace satlayout::thruster_design;

namespace {
DesignSpec study_t() {
  return read_design_spec_file(std::string(SATLAYOUT_SOURCE_DIR) + "/examples/thrusters/study-t.yaml");
}
ThrusterOptimizerOptions small(const std::string& algorithm, int threads = 1) {
  ThrusterOptimizerOptions o;
  o.algorithm = algorithm;
  o.seed = 11;
  o.population = 16;
  o.generations = 15;
  o.threads = threads;
  return o;
}
}  // namespace

TEST(ThrusterOptimizer, EveryAlgorithmKeepsTheSeededReference) {
  const ThrusterDesignProblem problem(study_t());
  const double reference = problem.fitness(problem.seeds().front().x).front();
  for (const char* a : {"de", "ga", "sade", "pso", "cmaes"}) {
    const auto run = optimize_thrusters(problem, small(a));
    EXPECT_LE(run.best.objectives.front(), reference + 1e-12) << a;
    ASSERT_EQ(run.history.size(), 16u) << a;
    for (std::size_t g = 1; g < run.history.size(); ++g) {
      EXPECT_LE(run.history[g].best, run.history[g - 1].best) << a;  // best so far never rises
      EXPECT_GT(run.history[g].evaluations, run.history[g - 1].evaluations) << a;
    }
    EXPECT_EQ(run.evaluations, run.history.back().evaluations);
    EXPECT_EQ(run.best.objectives, problem.fitness(run.best_x)) << a;
  }
}

TEST(ThrusterOptimizer, SameSeedSameRunForAnyThreadCount) {
  const ThrusterDesignProblem problem(study_t());
  for (const char* a : {"de", "pso"}) {
    const auto one = optimize_thrusters(problem, small(a, 1));
    const auto two = optimize_thrusters(problem, small(a, 2));
    const auto again = optimize_thrusters(problem, small(a, 1));
    EXPECT_EQ(one.best_x, two.best_x) << a;
    EXPECT_EQ(one.best_x, again.best_x) << a;
    ASSERT_EQ(one.history.size(), two.history.size());
    for (std::size_t g = 0; g < one.history.size(); ++g) {
      EXPECT_EQ(one.history[g].best, two.history[g].best);
      EXPECT_EQ(one.history[g].median, two.history[g].median);
    }
  }
}

TEST(ThrusterOptimizer, BadArgumentsThrow) {
  const ThrusterDesignProblem problem(study_t());
  EXPECT_THROW(optimize_thrusters(problem, small("simplex")), std::invalid_argument);
  EXPECT_THROW(optimize_thrusters(problem, small("nsga2")), std::invalid_argument);  // one objective
  auto o = small("sade");
  o.population = 6;
  EXPECT_THROW(optimize_thrusters(problem, o), std::invalid_argument);
}

TEST(ThrusterOptimizer, Nsga2FrontIsNonDominated) {
  auto spec = study_t();
  spec.objective = Objective::pareto;
  spec.optimizer.algorithm = "nsga2";
  const ThrusterDesignProblem problem(spec);
  const auto run = optimize_thrusters(problem, small("nsga2", 2));
  EXPECT_EQ(run.population, 16);
  ASSERT_FALSE(run.front.empty());
  for (const auto& a : run.front)
    for (const auto& b : run.front) {
      const bool dominates = b.total_on_time <= a.total_on_time && b.e_min <= a.e_min &&
                             (b.total_on_time < a.total_on_time || b.e_min < a.e_min);
      if (a.feasible && b.feasible) {
        EXPECT_FALSE(dominates);
      }
    }
  for (std::size_t k = 1; k < run.front.size(); ++k)
    EXPECT_LE(run.front[k - 1].total_on_time, run.front[k].total_on_time);
}

TEST(ThrusterOptimizer, PolishNeverWorsens) {
  const ThrusterDesignProblem problem(study_t());
  auto o = small("de");
  const auto plain = optimize_thrusters(problem, o);
  o.polish = true;
  o.polish_evaluations = 300;
  const auto polished = optimize_thrusters(problem, o);
  EXPECT_TRUE(polished.polished);
  EXPECT_LE(polished.best.objectives.front(), plain.best.objectives.front());
  EXPECT_NEAR(plain.best.objectives.front() - polished.best.objectives.front(), polished.polish_gain, 1e-12);
  EXPECT_EQ(polished.evaluations, plain.evaluations + polished.polish_evaluations);
}

TEST(ThrusterStudy, CellsAreIndependentOfThreads) {
  auto spec = study_t();
  spec.optimizer.population = 10;
  spec.optimizer.generations = 5;
  StudyOptions so;
  so.counts = {4, 6};
  so.algorithms = {"de", "ga"};
  so.runs = 2;
  so.threads = 1;
  const auto a = run_thruster_study(spec, so);
  so.threads = 2;
  const auto b = run_thruster_study(spec, so);
  ASSERT_EQ(a.size(), 4u);
  for (std::size_t c = 0; c < a.size(); ++c) {
    EXPECT_EQ(a[c].best, b[c].best);
    EXPECT_EQ(a[c].median, b[c].median);
    EXPECT_LE(a[c].best, a[c].median);
    EXPECT_LE(a[c].median, a[c].worst);
    for (std::size_t r = 0; r < a[c].runs.size(); ++r) EXPECT_EQ(a[c].runs[r].best_x, b[c].runs[r].best_x);
  }
  EXPECT_THROW(spec_for_count([&] {
                 auto s = spec;
                 s.faces[0] = {Face::px};
                 return s;
               }(), 4),
               std::invalid_argument);
}
