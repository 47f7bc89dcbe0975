#include "satlayout/report/layout_run_files.hpp"

#include "satlayout/io/json_output.hpp"
#include "satlayout/io/output_set.hpp"

#include "satlayout/core/error.hpp"
#include "satlayout/io/text_table.hpp"
#include "satlayout/report/layout_result_json.hpp"
#include "satlayout/report/layout_svg.hpp"

#include <fmt/format.h>

#include <memory>
#include <stdexcept>

#include <cmath>
#include <set>

namespace satlayout::layout {
namespace {

std::string number(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : "-"; }

}  // namespace

nlohmann::json layout_run_set_json(const LayoutRunSet& set) {
  const LayoutRun& best = set.best();
  auto j = layout_result_json(set.spec(), set.settings, best.pose, best.report, &set.runs, &set.statistics);
  j["interrupted"] = set.interrupted;
  j["runs_requested"] = set.requested_runs;
  return j;
}

nlohmann::json layout_timing_json(const LayoutRunSet& set) {
  auto runs = nlohmann::json::array();
  for (const auto& r : set.runs) runs.push_back({{"seed", r.seed}, {"seconds", r.seconds}, {"cpu_seconds", r.cpu_seconds}});
  const auto& s = set.statistics;
  return {{"format", kLayoutTimingFormat},
          {"units", {{"time", "s"}}},
          {"runs", runs},
          {"median_seconds", s.median_seconds},
          {"median_cpu_seconds", s.median_cpu_seconds},
          {"mean_seconds", s.mean_seconds},
          {"min_seconds", s.min_seconds},
          {"max_seconds", s.max_seconds}};
}

std::vector<std::pair<std::string, std::string>> layout_plans(const LayoutProblem& problem, const Pose& pose,
                                                              const VerificationReport& report,
                                                              const LayoutFileOptions& options) {
  std::vector<std::pair<std::string, std::string>> plans;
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
      if (options.circles) item.circles = problem.world_circles(i, pose);
      item.fixed = c.position_fixed;
      item.violated = violated.count(i) > 0;
      plan.items.push_back(std::move(item));
    }
    plan.com_xy = report.mass_properties.com_B.head<2>();
    plans.emplace_back(plan.domain.face + ".svg", layout_plan_svg(plan, options.circles));
  }
  return plans;
}

void write_layout_run_files(const LayoutRunSet& set, const std::filesystem::path& dir,
                            const LayoutFileOptions& options) {
  const LayoutRun& best = set.best();
  // Serialise first, so that a failure there writes nothing.
  const std::string result = dump_checked_json(layout_run_set_json(set), "the layout result");
  const std::string timing = dump_checked_json(layout_timing_json(set), "the layout timing");
  const auto plans = layout_plans(*set.problem, best.pose, best.report, options);
  OutputSet out(dir, "result.json");  // an unusable folder: OutputPathError (exit 2)
  for (const auto& [name, svg] : plans) out.add(name, svg);
  out.add("timing.json", timing);
  out.add("result.json", result);
  out.commit();
}

std::string layout_run_summary(const LayoutRunSet& set) {
  TextTable t({"run", "seed", "feasible", "objective [kg*m^2]", "time [s]", "cpu [s]", "steps",
               "deepest overlap [m]"});
  for (std::size_t k = 0; k < set.runs.size(); ++k) {
    const auto& r = set.runs[k];
    t.add_row({std::to_string(k + 1), std::to_string(r.seed), r.report.feasible ? "yes" : "no",
               number(r.report.objective), fmt::format("{:.3f}", r.seconds), fmt::format("{:.3f}", r.cpu_seconds),
               std::to_string(r.annealing_steps), number(r.report.deepest_overlap)});
  }
  const auto& stats = set.statistics;
  std::string s = t.render();
  s += fmt::format("success rate {}/{} ({:.0f} %), best f {} kg*m^2, median f {} kg*m^2 (feasible runs), "
                   "median time {:.3f} s (cpu {:.3f} s)\n",
                   stats.feasible, stats.runs, 100 * stats.success_rate, number(stats.best_objective),
                   number(stats.median_objective), stats.median_seconds, stats.median_cpu_seconds);
  if (set.interrupted)
    s += fmt::format("interrupted: {} of {} runs finished\n", set.runs.size(), set.requested_runs);
  return s;
}

}  // namespace satlayout::layout
