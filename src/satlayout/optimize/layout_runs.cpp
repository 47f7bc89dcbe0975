#include "satlayout/optimize/layout_runs.hpp"

#include "satlayout/core/validation.hpp"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <mutex>
#include <optional>
#include <string>

namespace satlayout::layout {

LayoutRunSet run_layouts(const LayoutSpec& spec, const OptimizerSettings& settings, const LayoutRunOptions& options) {
  validate(spec);
  validate(settings);
  auto problem = std::make_shared<const LayoutProblem>(spec);
  const LayoutAlgorithmSettings resolved = resolve(settings, *problem);
  return run_layouts(std::move(problem), resolved, options);
}

LayoutRunSet run_layouts(std::shared_ptr<const LayoutProblem> problem, const LayoutAlgorithmSettings& resolved,
                         const LayoutRunOptions& options) {
  if (options.threads < 0)
    invalid_field("threads", std::to_string(options.threads), "must not be negative (0: one a hardware thread)");
  validate(resolved);
  LayoutRunSet set;
  set.problem = std::move(problem);
  set.settings = resolved;
  const auto& settings = set.settings;
  set.requested_runs = settings.runs;
  std::atomic<bool> stop_seen{false};
  std::mutex progress_mutex;
  auto stopped = [&] {
    if (stop_seen.load()) return true;
    if (options.stop && options.stop()) stop_seen.store(true);
    return stop_seen.load();
  };
  // Slot k holds run k (seed + k) once it finished uninterrupted.
  std::vector<std::optional<LayoutRun>> slots(static_cast<std::size_t>(settings.runs));
  auto one_run = [&](int k) {
    if (stopped()) return;
    const std::uint64_t seed = settings.seed + static_cast<std::uint64_t>(k);
    bool cut = false;
    LayoutRun run = optimize_layout_run(*set.problem, settings, seed, [&](int step, double merit) {
      if (options.progress) {
        const std::lock_guard lock(progress_mutex);
        options.progress(k, step, merit);
      }
      if (stopped()) cut = true;
      return !cut;
    });
    // A stop during the run cut its annealing short: it is not a finished run.
    if (!cut) slots[static_cast<std::size_t>(k)] = std::move(run);
  };
  const int threads = options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
  // The arena bounds every thread the runs use, the parallel candidates of a
  // run's annealing included.
  tbb::task_arena arena(threads);
  if (threads == 1 || settings.runs == 1) {
    arena.execute([&] {
      for (int k = 0; k < settings.runs; ++k) one_run(k);
    });
  } else {
    // Each worker takes the next run in seed order, so runs start in order.
    std::atomic<int> next{0};
    arena.execute([&] {
      tbb::parallel_for(0, threads, [&](int) {
        for (int k = next++; k < settings.runs; k = next++) one_run(k);
      });
    });
  }
  // The finished runs before the first one a stop cut or never started: the
  // set stays "seeds seed .. seed + n - 1" whatever the threads did.
  for (auto& slot : slots) {
    if (!slot) break;
    set.runs.push_back(std::move(*slot));
  }
  set.interrupted = static_cast<int>(set.runs.size()) < set.requested_runs;
  set.statistics = run_statistics(set.runs);
  return set;
}

}  // namespace satlayout::layout
