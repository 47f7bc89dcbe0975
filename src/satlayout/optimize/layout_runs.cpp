#include "satlayout/optimize/layout_runs.hpp"

namespace satlayout::layout {

LayoutRunSet run_layouts(const LayoutSpec& spec, const LayoutRunOptions& options) {
  validate(spec);
  return run_layouts(std::make_shared<const LayoutProblem>(spec), options);
}

LayoutRunSet run_layouts(std::shared_ptr<const LayoutProblem> problem, const LayoutRunOptions& options) {
  LayoutRunSet set;
  set.problem = std::move(problem);
  const auto& settings = set.problem->spec().settings;
  set.requested_runs = settings.runs;
  auto stopped = [&] { return options.stop && options.stop(); };
  for (int k = 0; k < settings.runs; ++k) {
    if (stopped()) break;
    const std::uint64_t seed = settings.seed + static_cast<std::uint64_t>(k);
    LayoutRun run = optimize_layout_run(*set.problem, seed, [&](int step, double merit) {
      if (options.progress) options.progress(k, step, merit);
      return !stopped();
    });
    // A stop during the run cut its annealing short: it is not a finished run.
    if (stopped()) break;
    set.runs.push_back(std::move(run));
  }
  set.interrupted = static_cast<int>(set.runs.size()) < set.requested_runs;
  set.statistics = run_statistics(set.runs);
  return set;
}

}  // namespace satlayout::layout
