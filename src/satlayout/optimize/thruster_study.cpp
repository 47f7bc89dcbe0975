#include "satlayout/optimize/thruster_study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace satlayout::optimize {

thruster_design::DesignSpec spec_for_count(const thruster_design::DesignSpec& spec, int count) {
  using thruster_design::Symmetry;
  thruster_design::DesignSpec s = spec;
  if (count == spec.count) return s;
  const bool uniform = std::all_of(spec.faces.begin(), spec.faces.end(), [&](const auto& f) { return f == spec.faces.front(); });
  if (!uniform)
    throw std::invalid_argument(fmt::format("the design gives per-thruster faces for {} thrusters; a study of {} "
                                            "thrusters needs one `faces` rule for all", spec.count, count));
  if (spec.symmetry != Symmetry::none && count % 2 != 0)
    throw std::invalid_argument(fmt::format("mirror symmetry needs even counts (got {})", count));
  s.count = count;
  s.faces.assign(static_cast<std::size_t>(s.free_thrusters()), spec.faces.front());
  s.initial.clear();
  s.initial_files.clear();
  for (std::size_t i = 0; i < spec.initial.size(); ++i)
    if (static_cast<int>(spec.initial[i].thrusters.size()) == count) {
      s.initial.push_back(spec.initial[i]);
      s.initial_files.push_back(spec.initial_files[i]);
    }
  thruster_design::validate(s);
  return s;
}

namespace {

struct StudyJob {
  std::size_t cell, run, problem;
};

// One problem per count; one cell per count and algorithm, `runs` empty runs each; one job per run.
struct StudyPlan {
  std::vector<std::unique_ptr<thruster_design::ThrusterDesignProblem>> problems;
  std::vector<StudyCell> cells;
  std::vector<StudyJob> jobs;
};

StudyPlan plan_study(const thruster_design::DesignSpec& spec, const StudyOptions& options) {
  StudyPlan plan;
  for (int count : options.counts) {
    plan.problems.push_back(std::make_unique<thruster_design::ThrusterDesignProblem>(spec_for_count(spec, count)));
    for (const auto& a : options.algorithms) {
      StudyCell c;
      c.count = count;
      c.algorithm = a;
      c.runs.resize(static_cast<std::size_t>(options.runs));
      plan.cells.push_back(std::move(c));
    }
  }
  for (std::size_t c = 0; c < plan.cells.size(); ++c)
    for (int r = 0; r < options.runs; ++r)
      plan.jobs.push_back({c, static_cast<std::size_t>(r), c / options.algorithms.size()});
  return plan;
}

// Run `job` single-threaded (seed + run index) into its cell; false if it was interrupted.
bool run_job(StudyPlan& plan, const StudyJob& job, const std::function<bool()>& stop) {
  const auto& problem = *plan.problems[job.problem];
  ThrusterOptimizerOptions o = optimizer_options_from(problem.spec());
  o.algorithm = plan.cells[job.cell].algorithm;
  o.seed = problem.spec().optimizer.seed + job.run;
  o.threads = 1;
  o.stop = stop;
  const auto r = optimize_thrusters(problem, o);
  StudyRun& s = plan.cells[job.cell].runs[job.run];
  s.seed = o.seed;
  s.fitness = r.best.objectives.front();
  s.e_min = r.best.e_min;
  s.total_on_time = r.best.total_on_time;
  s.fuel = r.best.fuel;
  s.error = r.best.error;
  s.commanded_error = r.best.commanded_error;
  s.feasible = r.best.feasible;
  s.evaluations = r.evaluations;
  s.best_x = r.best_x;
  s.cpu_seconds = r.cpu_seconds;
  return !r.interrupted;
}

// The jobs on `threads` workers, each taking the next job; progress from the
// calling thread. Returns per job whether it finished; rethrows a worker's error.
std::vector<char> run_jobs(StudyPlan& plan, const StudyOptions& options, bool& stopped_out) {
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex m;
  std::condition_variable cv;
  std::exception_ptr error;
  std::vector<char> finished(plan.jobs.size(), 0);  // by job; written by its worker only
  std::atomic<bool> stopped{false};
  // Called from the workers: a stop seen once holds for all of them.
  const std::function<bool()> stop_requested = [&] {
    if (!stopped.load() && options.stop && options.stop()) stopped = true;
    return stopped.load();
  };
  auto worker = [&] {
    for (;;) {
      if (stop_requested()) break;
      const std::size_t j = next.fetch_add(1);
      if (j >= plan.jobs.size()) break;
      try {
        finished[j] = run_job(plan, plan.jobs[j], options.stop ? stop_requested : std::function<bool()>()) ? 1 : 0;
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        if (!error) error = std::current_exception();
      }
      done.fetch_add(1);
      cv.notify_one();
    }
  };
  const int t = std::max(1, std::min<int>(options.threads, static_cast<int>(plan.jobs.size())));
  std::vector<std::thread> pool;
  for (int i = 0; i < t; ++i) pool.emplace_back(worker);
  {
    std::unique_lock<std::mutex> lock(m);
    for (;;) {
      const std::size_t d = done.load();
      if (options.on_run) options.on_run(d, plan.jobs.size());
      if (d >= plan.jobs.size() || (stopped.load() && d >= next.load())) break;
      cv.wait_for(lock, std::chrono::milliseconds(200));
    }
  }
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
  stopped_out = stopped.load();
  return finished;
}

// After a stop: keep the finished runs only; a cell without any is left out.
void keep_finished_runs(StudyPlan& plan, const std::vector<char>& finished) {
  for (std::size_t c = 0; c < plan.cells.size(); ++c) {
    std::vector<StudyRun> kept;
    for (std::size_t j = 0; j < plan.jobs.size(); ++j)
      if (plan.jobs[j].cell == c && finished[j]) kept.push_back(plan.cells[c].runs[plan.jobs[j].run]);
    plan.cells[c].runs = std::move(kept);
  }
  auto& cells = plan.cells;
  cells.erase(std::remove_if(cells.begin(), cells.end(), [](const StudyCell& c) { return c.runs.empty(); }), cells.end());
}

double median_of_sorted(const std::vector<double>& v) {
  const std::size_t mid = v.size() / 2;
  return v.size() % 2 ? v[mid] : 0.5 * (v[mid - 1] + v[mid]);
}

// Best, median, worst objective and the best run; CPU time median and total.
void summarise(StudyCell& c) {
  std::vector<double> f, cpu;
  for (const auto& r : c.runs) {
    f.push_back(r.fitness);
    cpu.push_back(r.cpu_seconds);
    c.cpu_seconds_total += r.cpu_seconds;
  }
  c.best_run = static_cast<std::size_t>(std::min_element(f.begin(), f.end()) - f.begin());
  std::sort(f.begin(), f.end());
  std::sort(cpu.begin(), cpu.end());
  c.best = f.front();
  c.worst = f.back();
  c.median = median_of_sorted(f);
  c.cpu_seconds_median = median_of_sorted(cpu);
}

}  // namespace

std::vector<StudyCell> run_thruster_study(const thruster_design::DesignSpec& spec, const StudyOptions& options) {
  if (options.runs < 1) throw std::invalid_argument("runs must be >= 1");
  StudyPlan plan = plan_study(spec, options);
  bool stopped = false;
  const auto finished = run_jobs(plan, options, stopped);
  if (stopped) keep_finished_runs(plan, finished);
  for (auto& c : plan.cells) summarise(c);
  return std::move(plan.cells);
}

}  // namespace satlayout::optimize
