#include "layout_command.hpp"

#include "satlayout/core/error.hpp"
#include "satlayout/core/interrupt.hpp"
#include "satlayout/core/progress.hpp"
#include "satlayout/io/atomic_file.hpp"
#include "satlayout/io/output_folder.hpp"
#include "satlayout/io/text_table.hpp"
#include "satlayout/layout/layout_problem.hpp"
#include "satlayout/optimize/layout_runs.hpp"
#include "satlayout/report/layout_result_check.hpp"
#include "satlayout/report/layout_run_files.hpp"
#include "satlayout/layout/layout_spec_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace satlayout::cli {
namespace {

using namespace satlayout::layout;

std::string number(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : "-"; }

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string constraints_table(const VerificationReport& report) {
  TextTable t({"constraint", "value", "sense", "limit", "margin", "unit", "ok"});
  for (const auto& c : report.constraints)
    t.add_row({c.name, number(c.value), c.at_most ? "<=" : ">=", number(c.limit), number(c.margin()),
               c.unit.empty() ? "-" : c.unit, c.satisfied ? "yes" : "NO"});
  return t.render();
}

}  // namespace

int run_layout_optimize(const LayoutOptimizeOptions& options) {
  auto [spec, settings] = read_layout_file(options.spec_file);
  if (options.seed) settings.seed = *options.seed;
  if (options.runs) {
    if (*options.runs < 1 || *options.runs > 10000) throw UsageError("--runs must lie in [1, 10000]");
    settings.runs = *options.runs;
  }
  if (options.time_limit) settings.time_limit = *options.time_limit;
  if (options.max_evaluations) settings.max_evaluations = *options.max_evaluations;
  if (options.stall_window) settings.stall_window = *options.stall_window;
  if (options.stall_tolerance) settings.stall_tolerance = *options.stall_tolerance;
  if (options.threads < 0) throw UsageError("--threads must not be negative (0: all hardware threads)");
  try {
    validate(settings);
  } catch (const InputError& e) {
    throw UsageError(fmt::format("{} (from the command line or {})", e.what(), options.spec_file));
  }
  const std::filesystem::path dir = options.out_dir.empty() ? "." : options.out_dir;
  const OutputFolder held(dir);  // made and locked for the run: a second one fails at once

  validate(spec);
  // The auto settings are resolved for the problem: the progress counts its runs.
  const auto problem = std::make_shared<const LayoutProblem>(spec);
  const LayoutAlgorithmSettings resolved = resolve(settings, *problem);
  const int runs = resolved.runs;
  const std::size_t steps = static_cast<std::size_t>(std::max(1, resolved.iterations));
  Progress progress(fmt::format("layout {}", std::filesystem::path(options.spec_file).filename().string()),
                    static_cast<std::size_t>(runs) * steps, progress_wanted(options.quiet));
  const InterruptGuard interrupt_guard;  // SIGINT/SIGTERM: keep the finished runs (core/interrupt.hpp)
  LayoutRunOptions run_options;
  run_options.stop = interrupt_requested;
  run_options.threads = options.threads;
  run_options.progress = [&](int k, int step, double merit) {
    progress.update(static_cast<std::size_t>(k) * steps + static_cast<std::size_t>(step),
                    fmt::format("run {}/{}, merit {:.6g}", k + 1, runs, merit));
  };
  const LayoutRunSet set = run_layouts(problem, resolved, run_options);
  progress.finish(fmt::format("{}/{} feasible", set.statistics.feasible, set.statistics.runs));
  if (set.empty()) {
    fmt::print(stderr, "satlayout: interrupted before the first run finished; nothing written\n");
    return kExitInterrupted;
  }

  write_layout_run_files(set, dir, LayoutFileOptions{options.circles});
  if (set.interrupted) {
    fmt::print(stderr, "satlayout: interrupted: wrote the best of the {} of {} runs that finished to {}\n",
               set.runs.size(), set.requested_runs, (dir / "result.json").string());
    if (!options.quiet) std::fputs(layout_run_summary(set).c_str(), stdout);
    return kExitInterrupted;
  }
  if (!options.quiet) {
    std::fputs(layout_run_summary(set).c_str(), stdout);
    fmt::print("wrote {}, timing.json and one SVG plan per face (best run, seed {})\n",
               (dir / "result.json").string(), set.best().seed);
  }
  return set.best().report.feasible ? 0 : kExitInfeasible;
}

int run_layout_check(const LayoutCheckOptions& options) {
  const SpecNode root = load_spec_file(options.result_file);
  // The claims, read strictly as JSON (types matter: feasible must be a
  // boolean, not the string "yes").
  nlohmann::json file;
  try {
    file = nlohmann::json::parse(read_text_file(options.result_file));
  } catch (const nlohmann::json::exception& e) {
    root.fail(fmt::format("a layout result must be JSON ({})", e.what()));
  }
  check_result_claim_types(file, root);
  // Everything reported is recomputed from the geometry and masses.
  const LayoutSpec spec = read_layout_spec(root, SpecForm::result);
  const VerificationReport report = verify_layout(spec, spec_pose(spec));
  std::vector<std::string> disagreements = result_disagreements(file, report);
  for (auto& d : design_disagreements(file, root, spec_pose(spec))) disagreements.push_back(std::move(d));
  if (!options.quiet) std::fputs(constraints_table(report).c_str(), stdout);
  for (const auto& d : disagreements) fmt::print("{}\n", d);
  const bool ok = report.feasible && disagreements.empty();
  const auto failed = std::count_if(report.constraints.begin(), report.constraints.end(),
                                    [](const ConstraintCheck& c) { return !c.satisfied; });
  fmt::print("{}: {} ({} constraints, {} violated), objective {} kg*m^2{}\n", options.result_file,
             ok ? "feasible" : "NOT feasible", report.constraints.size(), failed, number(report.objective),
             disagreements.empty() ? "" : fmt::format("; {} stored claims disagree", disagreements.size()));
  return ok ? 0 : kExitInfeasible;
}

}  // namespace satlayout::cli
