#include "thrusters_design_command.hpp"

#include "satlayout/api/thrusters_compare.hpp"
#include "satlayout/api/thrusters_optimize.hpp"
#include "satlayout/api/thrusters_study.hpp"
#include "satlayout/core/enum_names.hpp"
#include "satlayout/core/interrupt.hpp"
#include "satlayout/io/output_folder.hpp"
#include "satlayout/thruster_design/design_reader.hpp"
#include "satlayout/thrusters/thruster_config.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace satlayout::cli {
namespace {

namespace td = thruster_design;

std::string in_dir(const std::string& dir, const std::string& name) {
  return (std::filesystem::path(dir) / name).string();
}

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

// "4,6,8": plain integers (their range is the request's rule).
std::vector<int> parse_counts(const std::string& text) {
  std::vector<int> counts;
  for (const auto& c : split(text)) {
    char* end = nullptr;
    const long v = std::strtol(c.c_str(), &end, 10);
    if (c.empty() || *end != '\0' || v < 1 || v > thrusters::kMaxThrusters)
      throw UsageError(fmt::format("--counts '{}': '{}' is not a thruster count in 1..{}", text, c,
                                   thrusters::kMaxThrusters));
    counts.push_back(static_cast<int>(v));
  }
  return counts;
}

std::string describe(const td::ConstraintCheck& c) {
  return fmt::format("{}{}: value {:.6g} {}, limit {} {:.6g} {}", c.name, c.com < 0 ? "" : fmt::format(" (CoM {})", c.com),
                     c.value, c.unit, c.relation, c.limit, c.unit);
}

void print_optimize_summary(const api::ThrusterOptimizeResult& r) {
  const auto& best = r.run.best;
  fmt::print("objective {} = {:.6g}; total on-time {:.6g} s, e_min {:.4g} rad, fired error {:.3g} N*m "
             "(commanded {:.3g}); {} evaluations\n",
             enum_name(r.spec.objective), best.objectives.front(), best.total_on_time, best.e_min, best.error,
             best.commanded_error, r.run.evaluations);
  if (r.reference_evaluation)
    fmt::print("reference {}: total on-time {:.6g} s -> {:.1f} % less\n", r.spec.reference_file,
               r.reference_evaluation->total_on_time, 100 * (1 - best.total_on_time / r.reference_evaluation->total_on_time));
}

}  // namespace

int run_thrusters_optimize(const ThrustersOptimizeOptions& options) {
  api::ThrusterOptimizeRequest req;
  req.spec = td::read_design_spec_file(options.design_file);
  if (!options.algorithm.empty()) req.algorithm = options.algorithm;
  req.seed = options.seed;
  req.threads = options.threads;
  req.population = options.population;
  req.generations = options.generations;
  req.polish = options.polish;
  validate_request([&] { req.validate(); }, options.algorithm.empty() ? FlagNames{} : FlagNames{{"design.optimizer.algorithm", "--algorithm"}});
  const OutputFolder held(options.out_dir);  // made and locked for the run: a second one fails at once

  ProgressDisplay display(options.quiet);
  const InterruptGuard interrupt_guard;  // SIGINT/SIGTERM: stop before the next generation, keep the best so far
  const auto r = api::run_thruster_optimize(req, interruptible_hooks(display));
  // One output set (io/output_set): staged, result.json renamed last.
  OutputSet out(options.out_dir, "result.json");
  api::write_thruster_optimize_files(r, out);
  out.commit();

  if (r.interrupted()) {
    fmt::print(stderr, "satlayout: interrupted: wrote the best of the {} of {} generations that finished to {}\n",
               r.run.generations_completed, r.run.generations, in_dir(options.out_dir, "result.json"));
    return kExitInterrupted;
  }
  if (!options.quiet) print_optimize_summary(r);
  if (!r.feasible()) {
    const auto& check = r.recheck;
    const auto& worst = check.constraints[static_cast<std::size_t>(std::max(check.most_violated, 0))];
    fmt::print(stderr, "satlayout: infeasible: no design found meets every constraint; most violated: {}\n",
               check.most_violated >= 0 ? describe(worst) : std::string("?"));
    return kExitInfeasible;
  }
  return kExitOk;
}

int run_thrusters_study(const ThrustersStudyOptions& options) {
  api::ThrusterStudyRequest req;
  req.spec = td::read_design_spec_file(options.design_file);
  req.population = options.population;
  req.generations = options.generations;
  req.seed = options.seed;
  req.counts = parse_counts(options.counts);
  req.algorithms = split(options.algorithms);
  req.runs = options.runs;
  req.threads = options.threads;
  FlagNames flags{{"runs", "--runs"}, {"threads", "--threads"}};
  for (std::size_t k = 0; k < req.counts.size(); ++k) flags[fmt::format("counts[{}]", k)] = "--counts";
  for (std::size_t k = 0; k < req.algorithms.size(); ++k) flags[fmt::format("algorithms[{}]", k)] = "--algorithms";
  validate_request([&] { req.validate(); }, flags);
  const OutputFolder held(options.out_dir);  // made and locked for the run: a second one fails at once

  ProgressDisplay display(options.quiet);
  const InterruptGuard interrupt_guard;  // SIGINT/SIGTERM: stop the runs under way, keep the finished ones
  const auto r = api::run_thruster_study(req, interruptible_hooks(display));
  if (r.empty()) {
    fmt::print(stderr, "satlayout: interrupted before the first run finished; nothing written\n");
    return kExitInterrupted;
  }
  // One output set (io/output_set): staged, study.json renamed last.
  OutputSet out(options.out_dir, "study.json");
  api::write_thruster_study_files(r, out);
  out.commit();
  if (!options.quiet) fmt::print("{}", api::thruster_study_markdown(r));
  if (r.interrupted()) {
    fmt::print(stderr, "satlayout: interrupted: wrote the {} of {} runs that finished to {}\n", r.runs_completed,
               r.runs_requested, in_dir(options.out_dir, "study.json"));
    return kExitInterrupted;
  }
  return kExitOk;
}

int run_thrusters_compare(const ThrustersCompareOptions& options) {
  api::ThrusterCompareRequest req;
  req.spec = td::read_design_spec_file(options.demands);
  for (const auto& file : {options.first, options.second}) {
    auto config = thrusters::read_thruster_config_file(file);
    const std::string label = api::compare_label(config, file);
    req.configs.push_back({std::move(config), label});
  }
  const auto r = api::run_thruster_compare(req);
  const OutputFolder held(options.out_dir);  // made and locked for the run: a second one fails at once
  OutputSet out(options.out_dir, "compare.json");
  api::write_thruster_compare_files(r, out);
  out.commit();
  const auto& c = r.comparison;
  for (std::size_t k = 0; k < c.labels.size(); ++k)
    fmt::print("{}: total on-time {:.6g} s, fired error {:.3g} N*m (commanded {:.3g})\n", c.labels[k],
               c.evaluations[k].per_com.front().total_on_time, c.evaluations[k].per_com.front().error,
               c.evaluations[k].per_com.front().commanded_error);
  return kExitOk;
}

}  // namespace satlayout::cli
