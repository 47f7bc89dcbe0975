#include "layout_command.hpp"

#include "satlayout/core/error.hpp"
#include "satlayout/core/progress.hpp"
#include "satlayout/io/atomic_file.hpp"
#include "satlayout/report/layout_svg.hpp"
#include "satlayout/io/text_table.hpp"
#include "satlayout/optimize/layout_optimizer.hpp"
#include "satlayout/report/layout_result_json.hpp"
#include "satlayout/layout/layout_spec_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

namespace satlayout::cli {
namespace {

using namespace satlayout::layout;

std::string number(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : "-"; }

void write_plans(const LayoutProblem& problem, const Pose& pose, const VerificationReport& report,
                 const std::filesystem::path& dir, bool circles) {
  const LayoutSpec& spec = problem.spec();
  std::set<std::size_t> violated;
  for (const auto& c : report.constraints)
    if (!c.satisfied) violated.insert(c.components.begin(), c.components.end());
  for (std::size_t d = 0; d < spec.domains.size(); ++d) {
    FacePlan plan;
    plan.domain = spec.domains[d];
    plan.title = fmt::format("{}: f = {:.6g} kg*m^2, {}", plan.domain.face, report.objective,
                             report.feasible ? "exactly feasible" : "NOT feasible");
    for (std::size_t i = 0; i < spec.components.size(); ++i) {
      const auto& c = spec.components[i];
      if (c.domain != d) continue;
      PlanItem item;
      item.label = c.name;
      item.footprint = component_footprint(c, pose[3 * i], pose[3 * i + 1], pose[3 * i + 2]);
      if (circles) item.circles = problem.world_circles(i, pose);
      item.fixed = c.position_fixed;
      item.violated = violated.count(i) > 0;
      plan.items.push_back(std::move(item));
    }
    plan.com_xy = report.mass_properties.com_B.head<2>();
    write_file_atomically((dir / (plan.domain.face + ".svg")).string(), layout_plan_svg(plan, circles));
  }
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

  const LayoutProblem problem(spec);
  const int runs = spec.settings.runs;
  std::vector<LayoutRun> results;
  Progress progress(fmt::format("layout {}", std::filesystem::path(options.spec_file).filename().string()),
                    static_cast<std::size_t>(runs) * std::max(1, spec.settings.iterations),
                    progress_wanted(options.quiet));
  for (int k = 0; k < runs; ++k) {
    const std::uint64_t seed = spec.settings.seed + static_cast<std::uint64_t>(k);
    const std::size_t done_before = static_cast<std::size_t>(k) * std::max(1, spec.settings.iterations);
    results.push_back(optimize_layout_run(problem, seed, [&](int step, double merit) {
      progress.update(done_before + static_cast<std::size_t>(step),
                      fmt::format("run {}/{}, merit {:.6g}", k + 1, runs, merit));
      return true;
    }));
  }
  const RunStatistics stats = run_statistics(results);
  progress.finish(fmt::format("{}/{} feasible", stats.feasible, stats.runs));
  const LayoutRun& best = results[stats.best_run];

  const auto json = layout_result_json(spec, best.pose, best.report, &results, &stats);
  write_file_atomically((dir / "result.json").string(), json.dump(2) + "\n");
  write_plans(problem, best.pose, best.report, dir, options.circles);

  if (!options.quiet) {
    TextTable t({"run", "seed", "feasible", "objective [kg*m^2]", "time [s]", "cpu [s]", "steps",
                 "deepest overlap [m]"});
    for (std::size_t k = 0; k < results.size(); ++k) {
      const auto& r = results[k];
      t.add_row({std::to_string(k + 1), std::to_string(r.seed), r.report.feasible ? "yes" : "no",
                 number(r.report.objective), fmt::format("{:.3f}", r.seconds), fmt::format("{:.3f}", r.cpu_seconds),
                 std::to_string(r.annealing_steps),
                 number(r.report.deepest_overlap)});
    }
    std::fputs(t.render().c_str(), stdout);
    fmt::print("success rate {}/{} ({:.0f} %), best f {} kg*m^2, median f {} kg*m^2 (feasible runs), "
               "median time {:.3f} s (cpu {:.3f} s)\n",
               stats.feasible, stats.runs, 100 * stats.success_rate, number(stats.best_objective),
               number(stats.median_objective), stats.median_seconds, stats.median_cpu_seconds);
    fmt::print("wrote {} and one SVG plan per face (best run, seed {})\n", (dir / "result.json").string(), best.seed);
  }
  return best.report.feasible ? 0 : kExitInfeasible;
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
