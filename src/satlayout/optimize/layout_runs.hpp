#pragma once
// Multi-start layout runs as a library call: what `satlayout layout
// optimize` does between reading the spec and writing the files, for any
// caller that builds a LayoutSpec in code (the bus design, the pipeline).
//
//   LayoutSpec spec = ...;                           // the problem
//   OptimizerSettings settings;                      // the algorithm's, `auto` where empty
//   LayoutRunSet set = run_layouts(spec, settings);  // validates both; settings.runs runs,
//                                                    // seeds seed, seed+1, ...
//   const LayoutRun& best = set.best();              // feasible first, then lowest f
//   write_layout_run_files(set, "out");    // report/layout_run_files.hpp
//
// Run k uses seed + k, so a set is reproducible run by run. The runs go in
// parallel on `threads` threads (TBB); each run is independent and the set
// keeps them in seed order, so the result does not depend on the thread
// count. The caller may stop a set early (`stop` is polled between annealing
// steps and before each run); a run cut short is dropped, the finished runs
// before the first dropped one are kept and the set is marked interrupted.

#include "satlayout/layout/layout_problem.hpp"
#include "satlayout/optimize/layout_optimizer.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace satlayout::layout {

struct LayoutRunOptions {
  // run (0-based), annealing step, best merit so far; for progress display.
  // Called from the worker threads, one call at a time.
  std::function<void(int run, int step, double merit)> progress;
  // Worker threads; 0: one a hardware thread. The results do not depend on
  // it. One by default, so that a caller's progress and stop see the runs in
  // seed order; `layout optimize --threads` sets it.
  int threads = 1;
  // Polled at safe points; true stops the set (see above).
  std::function<bool()> stop;
};

struct LayoutRunSet {
  std::shared_ptr<const LayoutProblem> problem;  // the problem the runs solved (spec, circles)
  LayoutAlgorithmSettings settings;              // what the runs used (every auto resolved)
  std::vector<LayoutRun> runs;                   // the finished runs, in seed order
  RunStatistics statistics;                      // over `runs`
  int requested_runs = 0;
  bool interrupted = false;                      // stopped before `requested_runs` finished

  const LayoutSpec& spec() const { return problem->spec(); }
  bool empty() const { return runs.empty(); }
  // The best finished run; the set must not be empty.
  const LayoutRun& best() const { return runs.at(statistics.best_run); }
};

// settings.runs runs from settings.seed, the settings resolved for the
// problem (resolve). Validates both first (InputError naming field, value
// and rule).
LayoutRunSet run_layouts(const LayoutSpec& spec, const OptimizerSettings& settings,
                         const LayoutRunOptions& options = {});
// The same on a problem already built (shared so the set can keep it), with
// settings already resolved for it.
LayoutRunSet run_layouts(std::shared_ptr<const LayoutProblem> problem, const LayoutAlgorithmSettings& settings,
                         const LayoutRunOptions& options = {});

}  // namespace satlayout::layout
