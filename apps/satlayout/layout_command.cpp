#include "layout_command.hpp"

#include "satlayout/core/error.hpp"
#include "satlayout/core/progress.hpp"
#include "satlayout/io/atomic_file.hpp"
#include "satlayout/io/text_table.hpp"
#include "satlayout/optimize/layout_runs.hpp"
#include "satlayout/report/layout_run_files.hpp"
#include "satlayout/layout/layout_spec_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace satlayout::cli {
namespace {

using namespace satlayout::layout;

std::string number(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : "-"; }

std::string constraints_table(const VerificationReport& report) {
  TextTable t({"constraint", "value", "sense", "limit", "margin", "unit", "ok"});
  for (const auto& c : report.constraints)
    t.add_row({c.name, number(c.value), c.at_most ? "<=" : ">=", number(c.limit), number(c.margin()),
               c.unit.empty() ? "-" : c.unit, c.satisfied ? "yes" : "NO"});
  return t.render();
}

}  // namespace

int run_layout_optimize(const LayoutOptimizeOptions& options) {
  LayoutSpec spec = read_layout_spec_file(options.spec_file);
  if (options.seed) spec.settings.seed = *options.seed;
  if (options.runs) {
    if (*options.runs < 1 || *options.runs > 10000) throw UsageError("--runs must lie in [1, 10000]");
    spec.settings.runs = *options.runs;
  }
  const std::filesystem::path dir = options.out_dir.empty() ? "." : options.out_dir;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw UsageError(fmt::format("--out {}: cannot create the output folder ({})", dir.string(), ec.message()));

  const int runs = spec.settings.runs;
  const std::size_t steps = static_cast<std::size_t>(std::max(1, spec.settings.iterations));
  Progress progress(fmt::format("layout {}", std::filesystem::path(options.spec_file).filename().string()),
                    static_cast<std::size_t>(runs) * steps, progress_wanted(options.quiet));
  LayoutRunOptions run_options;
  run_options.progress = [&](int k, int step, double merit) {
    progress.update(static_cast<std::size_t>(k) * steps + static_cast<std::size_t>(step),
                    fmt::format("run {}/{}, merit {:.6g}", k + 1, runs, merit));
  };
  const LayoutRunSet set = run_layouts(spec, run_options);
  progress.finish(fmt::format("{}/{} feasible", set.statistics.feasible, set.statistics.runs));

  write_layout_run_files(set, dir, LayoutFileOptions{options.circles});
  if (!options.quiet) {
    std::fputs(layout_run_summary(set).c_str(), stdout);
    fmt::print("wrote {}, timing.json and one SVG plan per face (best run, seed {})\n",
               (dir / "result.json").string(), set.best().seed);
  }
  return set.best().report.feasible ? 0 : kExitInfeasible;
}

int run_layout_check(const LayoutCheckOptions& options) {
  const SpecNode root = load_spec_file(options.result_file);
  const LayoutSpec spec = read_layout_spec(root, SpecForm::result);
  const Pose pose = spec_pose(spec);
  const VerificationReport report = verify_layout(spec, pose);
  bool consistent = true;
  std::string notes;
  // The verdict and objective written in the file must be the ones recomputed.
  if (const auto f = root.find("feasible"); f && f->boolean() != report.feasible) {
    consistent = false;
    notes += fmt::format("the file says feasible = {}, the check finds {}\n", f->boolean(), report.feasible);
  }
  if (const auto o = root.find("objective"); o && o->is_scalar()) {
    const double stated = o->number();
    if (std::abs(stated - report.objective) > 1e-9 * std::max(1.0, std::abs(report.objective))) {
      consistent = false;
      notes += fmt::format("the file says objective = {}, the check finds {} kg*m^2\n", stated, report.objective);
    }
  }
  if (!options.quiet) std::fputs(constraints_table(report).c_str(), stdout);
  std::fputs(notes.c_str(), stdout);
  const bool ok = report.feasible && consistent;
  const auto failed = std::count_if(report.constraints.begin(), report.constraints.end(),
                                    [](const ConstraintCheck& c) { return !c.satisfied; });
  fmt::print("{}: {} ({} constraints, {} violated), objective {} kg*m^2\n", options.result_file,
             ok ? "feasible" : "NOT feasible", report.constraints.size(), failed, number(report.objective));
  return ok ? 0 : kExitInfeasible;
}

}  // namespace satlayout::cli
