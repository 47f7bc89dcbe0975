#pragma once
// Component detail layout (docs/layout.md): multi-start finite-circle
// annealing + L-BFGS runs, verified exactly. What `satlayout layout
// optimize` computes and writes (<face>.svg, timing.json, result.json).
//
//   api::LayoutOptimizeRequest req = api::read_layout_optimize_request("examples/layout/teng-2010.yaml");
//   req.runs = 4;                                  // overrides optimizer.runs
//   const auto r = api::run_layout_optimize(req, hooks);
//   if (!r.empty()) { OutputSet out("out/teng", "result.json"); api::write_layout_optimize_files(r, out); out.commit(); }
//   r.feasible();                                  // the best run is exactly feasible

#include "satlayout/api/run_hooks.hpp"
#include "satlayout/io/output_set.hpp"
#include "satlayout/layout/layout_spec.hpp"
#include "satlayout/layout/optimizer_settings.hpp"
#include "satlayout/optimize/layout_runs.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace satlayout::api {

struct LayoutOptimizeRequest {
  layout::LayoutSpec spec;               //!< the problem
  layout::OptimizerSettings settings;    //!< the algorithm's (`auto` where empty), resolved for the problem by the run
  std::string spec_file;  //!< names the progress stage; may be empty
  // Overrides of settings; empty: the settings'.
  std::optional<std::uint64_t> seed;          //!< run k uses seed + k
  std::optional<int> runs;                    //!< [1, 10000] (the settings' rule)
  std::optional<double> time_limit;           //!< [s] of each run's annealing
  std::optional<long long> max_evaluations;   //!< L-BFGS evaluations of each run's annealing
  std::optional<int> stall_window;            //!< steps
  std::optional<double> stall_tolerance;      //!< relative fall of the best merit
  int threads = 0;  //!< worker threads for the runs (0: all); results do not depend on it

  layout::OptimizerSettings resolved_settings() const;  //!< settings with the overrides (auto still empty)
  void validate() const;  //!< threads, the settings with the overrides, the spec: every broken rule
};

// The problem and the settings of a layout file (layout/layout_spec_reader;
// errors name file, line and key).
LayoutOptimizeRequest read_layout_optimize_request(const std::string& spec_file);

struct LayoutOptimizeResult {
  layout::LayoutRunSet set;  //!< the finished runs (set.interrupted: the stop hook cut the set)

  bool empty() const { return set.empty(); }
  bool interrupted() const { return set.interrupted; }
  bool feasible() const { return !set.empty() && set.best().report.feasible; }
};

LayoutOptimizeResult run_layout_optimize(const LayoutOptimizeRequest& request, const RunHooks& hooks = {});

// <face>.svg (with the finite circles when `circles`), timing.json,
// result.json into `out`; the result must not be empty.
void write_layout_optimize_files(const LayoutOptimizeResult& result, OutputSet& out, bool circles = false);

}  // namespace satlayout::api
