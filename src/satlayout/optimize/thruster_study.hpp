#pragma once
// Study T's comparison (issue 8, item 5): for each thruster count and
// algorithm, `runs` independent optimisations (run k uses seed + k) of the
// same design spec with the count replaced, under equal budgets. Runs go to
// `threads` worker threads, each run single-threaded, results by index: the
// outcome does not depend on the thread count.

#include "satlayout/optimize/thruster_optimizer.hpp"

#include <vector>

namespace satlayout::optimize {

struct StudyRun {
  std::uint64_t seed = 0;
  double fitness = 0;        //!< the objective (penalty included)
  double e_min = 0;          //!< [rad]
  double total_on_time = 0;  //!< [s]
  double fuel = 0;           //!< [kg]
  double error = 0;          //!< [N*m] summed fired error of the demands (aggregated over the CoMs)
  double commanded_error = 0;  //!< [N*m] the same for the commanded thrusts, beside it
  bool feasible = false;
  long long evaluations = 0;
  std::vector<double> best_x;
  double cpu_seconds = 0;    //!< timing only
};

struct StudyCell {
  int count = 0;
  std::string algorithm;
  std::vector<StudyRun> runs;
  // Over the runs: best, median, worst objective; of the best run: e_min, on-time, fuel.
  double best = 0, median = 0, worst = 0;
  std::size_t best_run = 0;
  double cpu_seconds_median = 0, cpu_seconds_total = 0;  //!< timing only
};

struct StudyOptions {
  std::vector<int> counts;
  std::vector<std::string> algorithms;
  int runs = 10;
  int threads = 1;
  std::function<void(std::size_t done, std::size_t total)> on_run;  //!< progress, called from the calling thread
  // Checked before each run and inside every run (ThrusterOptimizerOptions::stop):
  // true ends the study; runs that had not finished are dropped, so every
  // cell returned holds only finished runs (fewer than `runs` after a stop,
  // and a cell without any is left out).
  std::function<bool()> stop;
};

// The spec for `count` thrusters: faces replicated from the spec's single
// face rule (a per-thruster `thruster_faces` list fits only its own count:
// std::invalid_argument otherwise); seeds of another count are dropped.
thruster_design::DesignSpec spec_for_count(const thruster_design::DesignSpec& spec, int count);

std::vector<StudyCell> run_thruster_study(const thruster_design::DesignSpec& spec, const StudyOptions& options);

}  // namespace satlayout::optimize
