#include "satlayout/optimize/layout_optimizer.hpp"

#include "satlayout/optimize/internal/layout_run_stages.hpp"

#include <algorithm>
#include <limits>

namespace satlayout::layout {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

bool asked_for(StopReason reason) {
  return reason == StopReason::stopped || reason == StopReason::evaluation_limit || reason == StopReason::time_limit;
}

LayoutRun optimize_layout_run(const LayoutProblem& problem, const LayoutAlgorithmSettings& settings, std::uint64_t seed,
                              const RunProgress& progress) {
  RunState s(problem, settings, seed, progress);
  start_chains(s);
  anneal_chains(s);
  pick_best_chain(s);
  refine(s);
  end_annealing(s);
  swap_descent(s);
  polish(s);
  repair(s);
  verify(s);
  return finish(s);
}

RunStatistics run_statistics(const std::vector<LayoutRun>& runs) {
  RunStatistics s;
  s.runs = static_cast<int>(runs.size());
  std::vector<double> objectives, seconds, cpu;
  for (const auto& r : runs) {
    seconds.push_back(r.seconds);
    cpu.push_back(r.cpu_seconds);
    if (r.report.feasible) {
      ++s.feasible;
      objectives.push_back(r.report.objective);
    }
  }
  if (runs.empty()) return s;
  s.success_rate = static_cast<double>(s.feasible) / s.runs;
  s.best_objective = objectives.empty() ? std::numeric_limits<double>::quiet_NaN()
                                        : *std::min_element(objectives.begin(), objectives.end());
  s.median_objective = median(objectives);
  s.median_seconds = median(seconds);
  s.median_cpu_seconds = median(cpu);
  s.mean_seconds = 0;
  for (double t : seconds) s.mean_seconds += t / seconds.size();
  s.min_seconds = *std::min_element(seconds.begin(), seconds.end());
  s.max_seconds = *std::max_element(seconds.begin(), seconds.end());
  // Best: feasible before infeasible, then the lowest objective; among
  // infeasible runs the smallest penalised violation.
  auto better = [](const LayoutRun& a, const LayoutRun& b) {
    if (a.report.feasible != b.report.feasible) return a.report.feasible;
    if (a.report.feasible) return a.report.objective < b.report.objective;
    return a.circles.penalty_sum < b.circles.penalty_sum;
  };
  for (std::size_t k = 1; k < runs.size(); ++k)
    if (better(runs[k], runs[s.best_run])) s.best_run = k;
  return s;
}

}  // namespace satlayout::layout
