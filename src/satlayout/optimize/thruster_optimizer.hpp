#pragma once
// Applies pagmo's algorithms to the thruster design problem (issue 8): de and
// sga (study T's DE and GA), sade, pso (pagmo's pso_gen), cmaes, and nsga2 for
// the two-objective `pareto` form; then an optional NLopt derivative-free
// polish (Sbplx, faces held) of the best individual. The population is
// evaluated in parallel where pagmo lets an algorithm hand its evaluations
// over in batches (the initial population always; pso and nsga2 in every
// generation); each evaluation is a pure function of its decision vector and
// results are stored by index, so a seed gives the same run for any thread
// count. pagmo headers stay inside thruster_optimizer.cpp.

#include "satlayout/thruster_design/design_problem.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace satlayout::optimize {

// "de", "ga", "sade", "pso", "cmaes", "nsga2".
const std::vector<std::string>& thruster_algorithms();

struct ThrusterOptimizerOptions {
  std::string algorithm = "de";
  std::uint64_t seed = 1;
  int threads = 1;
  int population = 50;
  int generations = 400;
  bool polish = false;
  int polish_evaluations = 2000;
  // Called after every generation with (generation, best objective so far).
  std::function<void(int, double)> on_generation;
  // Checked before every generation and every polish evaluation: true ends
  // the run there with the best found so far (ThrusterOptimization::interrupted).
  std::function<bool()> stop;
};

ThrusterOptimizerOptions optimizer_options_from(const thruster_design::DesignSpec& spec);

struct GenerationRecord {
  int generation = 0;            //!< 0 = the initial population
  double best = 0;               //!< best objective so far (first objective for pareto)
  double median = 0;             //!< median objective of the current population
  long long evaluations = 0;     //!< fitness evaluations so far
};

struct FrontPoint {
  std::vector<double> x;
  double total_on_time = 0;  //!< [s]
  double e_min = 0;          //!< [rad]
  bool feasible = false;
};

struct ThrusterOptimization {
  std::string algorithm;
  std::uint64_t seed = 0;
  int population = 0;   //!< as run (nsga2 rounds up to a multiple of 4)
  int generations = 0;
  std::vector<double> best_x;
  thruster_design::DesignEvaluation best;  //!< detailed evaluation of best_x
  std::vector<GenerationRecord> history;
  long long evaluations = 0;               //!< including the polish
  bool polished = false;
  int polish_evaluations = 0;
  double polish_gain = 0;                  //!< objective before - after the polish (>= 0)
  std::vector<FrontPoint> front;           //!< pareto only: the first non-dominated front, by on-time
  bool interrupted = false;                //!< `stop` ended the run early
  int generations_completed = 0;           //!< generations evolved (= generations unless interrupted)
  // Timing (never written to the reproducible outputs).
  double wall_seconds = 0;
  double cpu_seconds = 0;
};

// Throws std::invalid_argument for an unknown algorithm, an algorithm that
// does not fit the problem (nsga2 vs one objective), or a population too
// small for it (de 5, sade 7, cmaes 5, nsga2 8).
ThrusterOptimization optimize_thrusters(const thruster_design::ThrusterDesignProblem& problem,
                                        const ThrusterOptimizerOptions& options);

}  // namespace satlayout::optimize
