#include "satlayout/api/layout_optimize.hpp"

#include "satlayout/core/validation.hpp"
#include "satlayout/layout/layout_problem.hpp"
#include "satlayout/layout/layout_spec_reader.hpp"
#include "satlayout/optimize/layout_algorithm_settings.hpp"
#include "satlayout/report/layout_run_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <memory>

namespace satlayout::api {

layout::OptimizerSettings LayoutOptimizeRequest::resolved_settings() const {
  layout::OptimizerSettings o = settings;
  if (seed) o.seed = *seed;
  if (runs) o.runs = *runs;
  if (time_limit) o.time_limit = *time_limit;
  if (max_evaluations) o.max_evaluations = *max_evaluations;
  if (stall_window) o.stall_window = *stall_window;
  if (stall_tolerance) o.stall_tolerance = *stall_tolerance;
  return o;
}

void LayoutOptimizeRequest::validate() const {
  Violations v;
  if (threads < 0) v.add("threads", std::to_string(threads), "must not be negative (0: all hardware threads)");
  v.absorb([&] { layout::validate(resolved_settings()); });  // the overrides' rules are the file's
  v.absorb([&] { layout::validate(spec); });
  v.throw_if_any();
}

LayoutOptimizeRequest read_layout_optimize_request(const std::string& spec_file) {
  auto [spec, settings] = layout::read_layout_file(spec_file);
  LayoutOptimizeRequest req;
  req.spec = std::move(spec);
  req.settings = std::move(settings);
  req.spec_file = spec_file;
  return req;
}

LayoutOptimizeResult run_layout_optimize(const LayoutOptimizeRequest& request, const RunHooks& hooks) {
  request.validate();
  const auto problem = std::make_shared<const layout::LayoutProblem>(request.spec);
  // The auto settings resolved for the problem: the progress counts its runs.
  const layout::LayoutAlgorithmSettings settings = layout::resolve(request.resolved_settings(), *problem);
  const int runs = settings.runs;
  const std::size_t steps = static_cast<std::size_t>(std::max(1, settings.iterations));
  const std::string stage = file_stage("layout", request.spec_file);
  layout::LayoutRunOptions options;
  options.stop = [&] { return hooks.stop_requested(); };
  options.threads = request.threads;
  options.progress = [&](int k, int step, double merit) {
    hooks.report(stage, static_cast<std::size_t>(k) * steps + static_cast<std::size_t>(step),
                 static_cast<std::size_t>(runs) * steps, fmt::format("run {}/{}, merit {:.6g}", k + 1, runs, merit));
  };
  LayoutOptimizeResult r{layout::run_layouts(problem, settings, options)};
  hooks.finish(stage, fmt::format("{}/{} feasible", r.set.statistics.feasible, r.set.statistics.runs));
  return r;
}

void write_layout_optimize_files(const LayoutOptimizeResult& result, OutputSet& out, bool circles) {
  layout::add_layout_run_files(result.set, out, layout::LayoutFileOptions{circles});
}

}  // namespace satlayout::api
