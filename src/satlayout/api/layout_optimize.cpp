#include "satlayout/api/layout_optimize.hpp"

#include "satlayout/core/validation.hpp"
#include "satlayout/layout/layout_problem.hpp"
#include "satlayout/report/layout_run_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <memory>

namespace satlayout::api {

layout::LayoutSpec LayoutOptimizeRequest::resolved_spec() const {
  layout::LayoutSpec s = spec;
  auto& o = s.settings;
  if (seed) o.seed = *seed;
  if (runs) o.runs = *runs;
  if (time_limit) o.time_limit = *time_limit;
  if (max_evaluations) o.max_evaluations = *max_evaluations;
  if (stall_window) o.stall_window = *stall_window;
  if (stall_tolerance) o.stall_tolerance = *stall_tolerance;
  return s;
}

void LayoutOptimizeRequest::validate() const {
  Violations v;
  if (runs && (*runs < 1 || *runs > 10000)) v.add("optimizer.runs", std::to_string(*runs), "must lie in [1, 10000]");
  if (threads < 0) v.add("threads", std::to_string(threads), "must not be negative (0: all hardware threads)");
  const layout::LayoutSpec s = resolved_spec();
  v.absorb([&] { layout::validate(s.settings); });
  if (v.empty()) v.absorb([&] { layout::validate(s); });  // the whole spec repeats the settings' rules
  v.throw_if_any();
}

LayoutOptimizeResult run_layout_optimize(const LayoutOptimizeRequest& request, const RunHooks& hooks) {
  request.validate();
  const layout::LayoutSpec spec = request.resolved_spec();
  // The problem resolves the auto settings: the progress counts its runs.
  const auto problem = std::make_shared<const layout::LayoutProblem>(spec);
  const int runs = problem->spec().settings.runs;
  const std::size_t steps = static_cast<std::size_t>(std::max(1, spec.settings.iterations));
  const std::string stage = file_stage("layout", request.spec_file);
  layout::LayoutRunOptions options;
  options.stop = [&] { return hooks.stop_requested(); };
  options.threads = request.threads;
  options.progress = [&](int k, int step, double merit) {
    hooks.report(stage, static_cast<std::size_t>(k) * steps + static_cast<std::size_t>(step),
                 static_cast<std::size_t>(runs) * steps, fmt::format("run {}/{}, merit {:.6g}", k + 1, runs, merit));
  };
  LayoutOptimizeResult r{layout::run_layouts(problem, options)};
  hooks.finish(stage, fmt::format("{}/{} feasible", r.set.statistics.feasible, r.set.statistics.runs));
  return r;
}

void write_layout_optimize_files(const LayoutOptimizeResult& result, OutputSet& out, bool circles) {
  layout::add_layout_run_files(result.set, out, layout::LayoutFileOptions{circles});
}

}  // namespace satlayout::api
