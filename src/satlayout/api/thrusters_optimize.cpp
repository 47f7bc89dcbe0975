#include "satlayout/api/thrusters_optimize.hpp"

#include "satlayout/api/thrusters_compare.hpp"
#include "satlayout/core/enum_names.hpp"
#include "satlayout/core/validation.hpp"
#include "satlayout/io/json_output.hpp"
#include "satlayout/io/spec_node.hpp"
#include "satlayout/report/thruster_design_report.hpp"
#include "satlayout/report/thruster_design_svg.hpp"
#include "satlayout/report/thruster_svg.hpp"
#include "satlayout/report/thruster_yaml.hpp"
#include "satlayout/thrusters/thruster_analysis.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace satlayout::api {
namespace {

namespace td = thruster_design;

std::string timing_text(const ThrusterOptimizeResult& r) {
  const auto& run = r.run;
  const nlohmann::json timing{
      {"wall_seconds", run.wall_seconds},
      {"cpu_seconds", run.cpu_seconds},
      {"evaluations", run.evaluations},
      {"evaluations_per_cpu_second", run.cpu_seconds > 0 ? run.evaluations / run.cpu_seconds : 0.0},
      {"threads", r.spec.optimizer.threads}};
  return dump_checked_json(timing, "the timing");
}

std::string result_text(const ThrusterOptimizeResult& r) {
  auto j = optimization_result_json(r.spec, *r.problem, r.run, r.best, r.reference ? &*r.reference : nullptr,
                                    r.reference_evaluation ? &*r.reference_evaluation : nullptr);
  j["recheck_from_file"] = {
      {"file", "best.yaml"}, {"feasible", r.recheck.feasible}, {"objective_value", r.recheck.objectives}};
  return dump_checked_json(j, "the optimisation result");
}

}  // namespace

void require_thruster_algorithm(const td::DesignSpec& spec, const std::string& algorithm, const std::string& field) {
  const auto& names = optimize::thruster_algorithms();
  if (std::find(names.begin(), names.end(), algorithm) == names.end())
    invalid_field(field, algorithm, "not one of de, ga, sade, pso, cmaes, nsga2");
  if ((algorithm == "nsga2") != (spec.objective == td::Objective::pareto))
    invalid_field(field, algorithm,
                  fmt::format("the `{}` objective needs {}", enum_name(spec.objective),
                              spec.objective == td::Objective::pareto ? "nsga2" : "a single-objective algorithm"));
}

td::DesignSpec ThrusterOptimizeRequest::resolved_spec() const {
  td::DesignSpec s = spec;
  if (algorithm) s.optimizer.algorithm = *algorithm;
  if (seed) s.optimizer.seed = *seed;
  if (threads) s.optimizer.threads = *threads;
  if (population) s.optimizer.population = *population;
  if (generations) s.optimizer.generations = *generations;
  if (polish) s.optimizer.polish = true;
  return s;
}

void ThrusterOptimizeRequest::validate() const {
  const td::DesignSpec s = resolved_spec();
  Violations v;
  v.absorb([&] { require_thruster_algorithm(s, s.optimizer.algorithm, "design.optimizer.algorithm"); });
  v.absorb([&] { td::validate(s); });
  v.throw_if_any();
}

ThrusterOptimizeResult run_thruster_optimize(const ThrusterOptimizeRequest& request, const RunHooks& hooks) {
  request.validate();
  ThrusterOptimizeResult r;
  r.spec = request.resolved_spec();
  r.problem = std::make_shared<const td::ThrusterDesignProblem>(r.spec);
  auto opts = optimize::optimizer_options_from(r.spec);
  const std::string stage = fmt::format("thrusters optimize ({})", r.spec.optimizer.algorithm);
  const auto generations = static_cast<std::size_t>(r.spec.optimizer.generations);
  opts.on_generation = [&](int gen, double best) {
    hooks.report(stage, static_cast<std::size_t>(gen), generations, fmt::format("best {:.6g}", best));
  };
  opts.stop = [&] { return hooks.stop_requested(); };  // before the next generation: keeps the best so far
  r.run = optimize::optimize_thrusters(*r.problem, opts);
  hooks.finish(stage, fmt::format("best {:.6g}", r.run.best.objectives.front()));

  r.best = r.problem->encoding().decode(r.run.best_x);
  r.best.name = r.spec.base.name.empty() ? "optimised" : r.spec.base.name + "-optimised";
  r.best.source = fmt::format("satlayout thrusters optimize, algorithm {}, seed {}", r.run.algorithm, r.run.seed);
  // Judged from the text of the file: what a reviewer gets is what was optimised.
  const auto reread = thrusters::read_thruster_config(load_spec_text(best_config_yaml(r), "best.yaml"));
  r.recheck = td::evaluate_design(r.spec, reread, true);
  if (r.spec.has_reference()) {
    r.reference = td::in_design_context(r.spec, r.spec.reference);
    r.reference_evaluation = td::evaluate_design(r.spec, *r.reference, true);
  }
  return r;
}

std::string best_config_yaml(const ThrusterOptimizeResult& result) {
  return thruster_config_yaml(result.best,
                              {"Best thruster configuration found by satlayout thrusters optimize.",
                               "A thruster file: satlayout thrusters analyze|allocate read it unchanged."});
}

std::vector<std::pair<std::string, std::string>> thruster_optimize_files(const ThrusterOptimizeResult& r) {
  std::vector<std::pair<std::string, std::string>> f;
  f.emplace_back("best.yaml", best_config_yaml(r));
  f.emplace_back("convergence.svg", convergence_svg(r.run));
  f.emplace_back("config.svg", thruster_config_svg(r.best, thrusters::analyze_about(r.best, r.best.com_B.front())));
  const td::DesignEvaluation* ref = r.reference_evaluation ? &*r.reference_evaluation : nullptr;
  if (r.spec.objective == td::Objective::pareto) {
    f.emplace_back("front.json", dump_checked_json(pareto_front_json(r.run, ref), "the Pareto front"));
    f.emplace_back("front.csv", pareto_front_csv(r.run));
    f.emplace_back("front.svg", pareto_front_svg(r.run, ref));
  }
  if (ref) {
    const auto cmp = on_time_comparison({"reference", "optimised"}, {&*r.reference, &r.best}, {*ref, r.run.best});
    f.emplace_back("compare.json", dump_checked_json(on_time_comparison_json(r.spec, cmp), "the on-time comparison"));
    f.emplace_back("fig5-on-time.svg", on_time_comparison_svg(cmp));
  }
  f.emplace_back("timing.json", timing_text(r));
  f.emplace_back("result.json", result_text(r));
  return f;
}

void write_thruster_optimize_files(const ThrusterOptimizeResult& result, OutputSet& out) {
  for (const auto& [name, text] : thruster_optimize_files(result)) out.add(name, text);
}

}  // namespace satlayout::api
