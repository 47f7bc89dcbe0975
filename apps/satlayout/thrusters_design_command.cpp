#include "thrusters_design_command.hpp"

#include "satlayout/core/error.hpp"
#include "satlayout/core/interrupt.hpp"
#include "satlayout/core/progress.hpp"
#include "satlayout/io/json_output.hpp"
#include "satlayout/io/output_set.hpp"
#include "satlayout/io/spec_node.hpp"
#include "satlayout/optimize/thruster_optimizer.hpp"
#include "satlayout/optimize/thruster_study.hpp"
#include "satlayout/report/thruster_design_report.hpp"
#include "satlayout/report/thruster_design_svg.hpp"
#include "satlayout/report/thruster_svg.hpp"
#include "satlayout/report/thruster_yaml.hpp"
#include "satlayout/thruster_design/design_reader.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace satlayout::cli {
namespace {

namespace td = thruster_design;
constexpr int kExitInfeasible = 3;

std::string in_dir(const std::string& dir, const std::string& name) {
  return (std::filesystem::path(dir) / name).string();
}

std::string json_text(const nlohmann::json& j, const std::string& what) { return dump_checked_json(j, what); }

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    out.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

void check_algorithm(const td::DesignSpec& spec) {
  const auto& names = optimize::thruster_algorithms();
  if (std::find(names.begin(), names.end(), spec.optimizer.algorithm) == names.end())
    throw UsageError(fmt::format("--algorithm {}: not one of de, ga, sade, pso, cmaes, nsga2", spec.optimizer.algorithm));
  if ((spec.optimizer.algorithm == "nsga2") != (spec.objective == td::Objective::pareto))
    throw UsageError(fmt::format("--algorithm {}: the `{}` objective needs {}", spec.optimizer.algorithm,
                                 enum_name(spec.objective),
                                 spec.objective == td::Objective::pareto ? "nsga2" : "a single-objective algorithm"));
}

std::string describe(const td::ConstraintCheck& c) {
  return fmt::format("{}{}: value {:.6g} {}, limit {} {:.6g} {}", c.name, c.com < 0 ? "" : fmt::format(" (CoM {})", c.com),
                     c.value, c.unit, c.relation, c.limit, c.unit);
}

}  // namespace

int run_thrusters_optimize(const ThrustersOptimizeOptions& options) {
  td::DesignSpec spec = td::read_design_spec_file(options.design_file);
  if (!options.algorithm.empty()) spec.optimizer.algorithm = options.algorithm;
  if (options.seed) spec.optimizer.seed = *options.seed;
  if (options.threads) spec.optimizer.threads = *options.threads;
  if (options.population) spec.optimizer.population = *options.population;
  if (options.generations) spec.optimizer.generations = *options.generations;
  if (options.polish) spec.optimizer.polish = true;
  check_algorithm(spec);
  td::validate(spec);
  const OutputFolder held(options.out_dir);  // made and locked for the run: a second one fails at once

  const td::ThrusterDesignProblem problem(spec);
  auto opts = optimize::optimizer_options_from(spec);
  Progress progress(fmt::format("thrusters optimize ({})", spec.optimizer.algorithm),
                    static_cast<std::size_t>(spec.optimizer.generations), progress_wanted(options.quiet));
  opts.on_generation = [&](int gen, double best) {
    progress.update(static_cast<std::size_t>(gen), fmt::format("best {:.6g}", best));
  };
  // SIGINT/SIGTERM: stop before the next generation, keep the best so far (core/interrupt.hpp).
  const InterruptGuard interrupt_guard;
  opts.stop = interrupt_requested;
  const auto run = optimize::optimize_thrusters(problem, opts);
  progress.finish(fmt::format("best {:.6g}", run.best.objectives.front()));

  // One output set (io/output_set): staged, result.json renamed last.
  OutputSet out(options.out_dir, "result.json");
  thrusters::ThrusterConfig best = problem.encoding().decode(run.best_x);
  best.name = spec.base.name.empty() ? "optimised" : spec.base.name + "-optimised";
  best.source = fmt::format("satlayout thrusters optimize, algorithm {}, seed {}", run.algorithm, run.seed);
  const std::string best_file = in_dir(options.out_dir, "best.yaml");
  const std::string best_text =
      thruster_config_yaml(best, {"Best thruster configuration found by satlayout thrusters optimize.",
                                  "A thruster file: satlayout thrusters analyze|allocate read it unchanged."});
  out.add("best.yaml", best_text);
  // Re-check from the text of the file: what a reviewer gets is what was optimised.
  const auto reread = thrusters::read_thruster_config(load_spec_text(best_text, best_file));
  const auto recheck = td::evaluate_design(spec, reread, true);

  std::optional<thrusters::ThrusterConfig> ref_config;
  std::optional<td::DesignEvaluation> ref_eval;
  if (spec.has_reference()) {
    ref_config = td::in_design_context(spec, spec.reference);
    ref_eval = td::evaluate_design(spec, *ref_config, true);
  }
  auto j = optimization_result_json(spec, problem, run, best, ref_config ? &*ref_config : nullptr,
                                    ref_eval ? &*ref_eval : nullptr);
  j["recheck_from_file"] = {{"file", "best.yaml"}, {"feasible", recheck.feasible}, {"objective_value", recheck.objectives}};
  out.add("convergence.svg", convergence_svg(run));
  out.add("config.svg", thruster_config_svg(best, thrusters::analyze_about(best, best.com_B.front())));
  if (spec.objective == td::Objective::pareto) {
    const td::DesignEvaluation* ref = ref_eval ? &*ref_eval : nullptr;
    out.add("front.json", json_text(pareto_front_json(run, ref), "the Pareto front"));
    out.add("front.csv", pareto_front_csv(run));
    out.add("front.svg", pareto_front_svg(run, ref));
  }
  if (ref_eval) {
    OnTimeComparison cmp;
    cmp.labels = {"reference", "optimised"};
    auto names = [](const thrusters::ThrusterConfig& c) {
      std::vector<std::string> n;
      for (const auto& t : c.thrusters) n.push_back(t.name);
      return n;
    };
    cmp.thrusters = {names(*ref_config), names(best)};
    cmp.evaluations = {*ref_eval, run.best};
    out.add("compare.json", json_text(on_time_comparison_json(spec, cmp), "the on-time comparison"));
    out.add("fig5-on-time.svg", on_time_comparison_svg(cmp));
  }
  const nlohmann::json timing{{"wall_seconds", run.wall_seconds},
                              {"cpu_seconds", run.cpu_seconds},
                              {"evaluations", run.evaluations},
                              {"evaluations_per_cpu_second", run.cpu_seconds > 0 ? run.evaluations / run.cpu_seconds : 0.0},
                              {"threads", spec.optimizer.threads}};
  out.add("timing.json", json_text(timing, "the timing"));
  out.add("result.json", json_text(j, "the optimisation result"));
  out.commit();

  if (run.interrupted) {
    fmt::print(stderr, "satlayout: interrupted: wrote the best of the {} of {} generations that finished to {}\n",
               run.generations_completed, run.generations, in_dir(options.out_dir, "result.json"));
    return kExitInterrupted;
  }
  if (!options.quiet) {
    fmt::print("objective {} = {:.6g}; total on-time {:.6g} s, e_min {:.4g} rad, fired error {:.3g} N*m "
               "(commanded {:.3g}); {} evaluations\n",
               enum_name(spec.objective), run.best.objectives.front(), run.best.total_on_time, run.best.e_min,
               run.best.error, run.best.commanded_error, run.evaluations);
    if (ref_eval)
      fmt::print("reference {}: total on-time {:.6g} s -> {:.1f} % less\n", spec.reference_file, ref_eval->total_on_time,
                 100 * (1 - run.best.total_on_time / ref_eval->total_on_time));
  }
  if (!recheck.feasible) {
    const auto& worst = recheck.constraints[static_cast<std::size_t>(std::max(recheck.most_violated, 0))];
    fmt::print(stderr, "satlayout: infeasible: no design found meets every constraint; most violated: {}\n",
               recheck.most_violated >= 0 ? describe(worst) : std::string("?"));
    return kExitInfeasible;
  }
  return 0;
}

int run_thrusters_study(const ThrustersStudyOptions& options) {
  td::DesignSpec spec = td::read_design_spec_file(options.design_file);
  if (options.population) spec.optimizer.population = *options.population;
  if (options.generations) spec.optimizer.generations = *options.generations;
  if (options.seed) spec.optimizer.seed = *options.seed;
  td::validate(spec);
  optimize::StudyOptions so;
  for (const auto& c : split(options.counts)) {
    char* end = nullptr;
    const long v = std::strtol(c.c_str(), &end, 10);
    if (c.empty() || *end != '\0' || v < 1 || v > thrusters::kMaxThrusters)
      throw UsageError(fmt::format("--counts '{}': '{}' is not a thruster count in 1..{}", options.counts, c,
                                   thrusters::kMaxThrusters));
    so.counts.push_back(static_cast<int>(v));
  }
  for (const auto& a : split(options.algorithms)) {
    spec.optimizer.algorithm = a;
    check_algorithm(spec);
    so.algorithms.push_back(a);
  }
  if (options.runs < 1) throw UsageError("--runs must be >= 1");
  so.runs = options.runs;
  so.threads = options.threads.value_or(spec.optimizer.threads);
  for (int count : so.counts) {
    try {
      (void)optimize::spec_for_count(spec, count);
    } catch (const std::invalid_argument& e) {
      throw UsageError(fmt::format("--counts: {}", e.what()));
    }
  }
  const OutputFolder held(options.out_dir);  // made and locked for the run: a second one fails at once
  Progress progress("thrusters study", 0, progress_wanted(options.quiet));
  so.on_run = [&](std::size_t done, std::size_t total) { progress.update(done, fmt::format("{}/{} runs", done, total)); };
  // SIGINT/SIGTERM: stop the runs under way, keep the finished ones (core/interrupt.hpp).
  const InterruptGuard interrupt_guard;
  so.stop = interrupt_requested;
  const auto wall0 = std::chrono::steady_clock::now();
  const auto cells = optimize::run_thruster_study(spec, so);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  progress.finish();
  std::size_t finished = 0;
  for (const auto& c : cells) finished += c.runs.size();
  const std::size_t requested = so.counts.size() * so.algorithms.size() * static_cast<std::size_t>(so.runs);
  const bool interrupted = finished < requested;  // a signal after the last run loses nothing
  if (cells.empty()) {
    fmt::print(stderr, "satlayout: interrupted before the first run finished; nothing written\n");
    return kExitInterrupted;
  }

  // One output set (io/output_set): staged, study.json renamed last.
  auto study = study_json(spec, so, cells);
  study["interrupted"] = interrupted;
  study["runs_completed"] = finished;
  study["runs_requested"] = requested;
  std::string md = study_markdown(spec, so, cells);
  if (interrupted)
    md += fmt::format("\n**Interrupted**: {} of {} runs finished; the table holds the finished runs only.\n", finished,
                      requested);
  OutputSet out(options.out_dir, "study.json");
  out.add("study.md", md);
  out.add("fig4-fitness.svg", study_fitness_svg(cells));
  // Fig. 3 plots CPU time: like timing.json it differs from run to run.
  out.add("fig3-time.svg", study_time_svg(cells));
  nlohmann::json timing{{"wall_seconds", wall}, {"threads", so.threads}, {"cells", nlohmann::json::array()}};
  for (const auto& c : cells)
    timing["cells"].push_back({{"count", c.count},
                               {"algorithm", c.algorithm},
                               {"cpu_seconds_median", c.cpu_seconds_median},
                               {"cpu_seconds_total", c.cpu_seconds_total}});
  out.add("timing.json", json_text(timing, "the timing"));
  out.add("study.json", json_text(study, "the study"));
  out.commit();
  if (!options.quiet) fmt::print("{}", md);
  if (interrupted) {
    fmt::print(stderr, "satlayout: interrupted: wrote the {} of {} runs that finished to {}\n", finished, requested,
               in_dir(options.out_dir, "study.json"));
    return kExitInterrupted;
  }
  return 0;
}

int run_thrusters_compare(const ThrustersCompareOptions& options) {
  const td::DesignSpec spec = td::read_design_spec_file(options.demands);
  OnTimeComparison cmp;
  for (const auto& file : {options.first, options.second}) {
    const auto config = td::in_design_context(spec, thrusters::read_thruster_config_file(file));
    cmp.labels.push_back(config.name.empty() ? std::filesystem::path(file).stem().string() : config.name);
    std::vector<std::string> names;
    for (const auto& t : config.thrusters) names.push_back(t.name);
    cmp.thrusters.push_back(names);
    cmp.evaluations.push_back(td::evaluate_design(spec, config, true));
  }
  const OutputFolder held(options.out_dir);  // made and locked for the run: a second one fails at once
  const auto j = on_time_comparison_json(spec, cmp);
  OutputSet out(options.out_dir, "compare.json");
  out.add("fig5-on-time.svg", on_time_comparison_svg(cmp));
  out.add("compare.json", json_text(j, "the on-time comparison"));
  out.commit();
  for (std::size_t k = 0; k < cmp.labels.size(); ++k)
    fmt::print("{}: total on-time {:.6g} s, fired error {:.3g} N*m (commanded {:.3g})\n", cmp.labels[k],
               cmp.evaluations[k].per_com.front().total_on_time, cmp.evaluations[k].per_com.front().error,
               cmp.evaluations[k].per_com.front().commanded_error);
  return 0;
}

}  // namespace satlayout::cli
