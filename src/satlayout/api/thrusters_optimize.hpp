#pragma once
// Thruster configuration design (docs/thruster-design.md): a pagmo
// algorithm over the design problem, then best.yaml re-read and judged as
// written. What `satlayout thrusters optimize` computes and writes.
//
//   api::ThrusterOptimizeRequest req;
//   req.spec = thruster_design::read_design_spec_file("examples/thrusters/study-t.yaml");
//   req.generations = 50;                                   // overrides the file's
//   const auto r = api::run_thruster_optimize(req, hooks);  // hooks.stop: keep the best so far
//   r.recheck.feasible;                                     // best.yaml meets every constraint
//   OutputSet out("out/study-t", "result.json");
//   api::write_thruster_optimize_files(r, out);
//   out.commit();

#include "satlayout/api/run_hooks.hpp"
#include "satlayout/io/output_set.hpp"
#include "satlayout/optimize/thruster_optimizer.hpp"
#include "satlayout/thruster_design/design_evaluation.hpp"
#include "satlayout/thruster_design/design_problem.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace satlayout::api {

// `algorithm` is one of optimize::thruster_algorithms() and fits the
// objective (nsga2 exactly for `pareto`); InputError at `field` otherwise.
void require_thruster_algorithm(const thruster_design::DesignSpec& spec, const std::string& algorithm,
                                const std::string& field);

struct ThrusterOptimizeRequest {
  thruster_design::DesignSpec spec;
  // Overrides of spec.optimizer; empty: the spec's.
  std::optional<std::string> algorithm;
  std::optional<std::uint64_t> seed;
  std::optional<int> threads, population, generations;
  bool polish = false;  //!< also polish when the spec does not ask for it

  thruster_design::DesignSpec resolved_spec() const;  //!< spec with the overrides
  void validate() const;  //!< the algorithm, then every rule of the resolved spec
};

struct ThrusterOptimizeResult {
  thruster_design::DesignSpec spec;  //!< as run (overrides applied)
  std::shared_ptr<const thruster_design::ThrusterDesignProblem> problem;
  optimize::ThrusterOptimization run;  //!< history, best individual, timing (run.interrupted: stopped early)
  thrusters::ThrusterConfig best;      //!< the best configuration, named "<name>-optimised"
  thruster_design::DesignEvaluation recheck;  //!< best.yaml as written, re-read and evaluated
  std::optional<thrusters::ThrusterConfig> reference;  //!< the spec's reference in the design context
  std::optional<thruster_design::DesignEvaluation> reference_evaluation;

  bool feasible() const { return recheck.feasible; }
  bool interrupted() const { return run.interrupted; }
};

ThrusterOptimizeResult run_thruster_optimize(const ThrusterOptimizeRequest& request, const RunHooks& hooks = {});

// best.yaml: a thruster file the other commands read unchanged.
std::string best_config_yaml(const ThrusterOptimizeResult& result);

// best.yaml, convergence.svg, config.svg, front.{json,csv,svg} (pareto),
// compare.json and fig5-on-time.svg (with a reference), timing.json,
// result.json: (name, contents), names relative to the output folder.
std::vector<std::pair<std::string, std::string>> thruster_optimize_files(const ThrusterOptimizeResult& result);
void write_thruster_optimize_files(const ThrusterOptimizeResult& result, OutputSet& out);

}  // namespace satlayout::api
