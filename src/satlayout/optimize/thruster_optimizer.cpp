#include "satlayout/optimize/thruster_optimizer.hpp"

// The one translation unit of the thruster design that includes pagmo (its
// headers are slow to compile) and NLopt's C++ API.
#include <nlopt.hpp>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/utils/multi_objective.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <stdexcept>
#include <thread>

namespace satlayout::optimize {
namespace {

using thruster_design::ThrusterDesignProblem;

// pagmo's view of the design problem: bounds, objectives, fitness. It holds
// a pointer; the problem outlives every population of one run.
struct PagmoDesignProblem {
  const ThrusterDesignProblem* problem = nullptr;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return problem->fitness(x); }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {problem->encoding().lower(), problem->encoding().upper()};
  }
  pagmo::vector_double::size_type get_nobj() const { return static_cast<pagmo::vector_double::size_type>(problem->objectives()); }
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::constant; }
  std::string get_name() const { return "satlayout thruster design"; }
};

// Batch evaluation on a fixed number of threads: contiguous chunks, results
// written by index, so the answer does not depend on the thread count.
struct ThreadedBatchEvaluator {
  int threads = 1;

  pagmo::vector_double operator()(const pagmo::problem& prob, const pagmo::vector_double& dvs) const {
    const std::size_t dim = prob.get_nx();
    const std::size_t nf = prob.get_nf();
    const std::size_t n = dim == 0 ? 0 : dvs.size() / dim;
    pagmo::vector_double out(n * nf);
    auto work = [&](std::size_t begin, std::size_t end) {
      pagmo::vector_double x(dim);
      for (std::size_t k = begin; k < end; ++k) {
        std::copy(dvs.begin() + static_cast<std::ptrdiff_t>(k * dim),
                  dvs.begin() + static_cast<std::ptrdiff_t>((k + 1) * dim), x.begin());
        const auto f = prob.fitness(x);  // counts the evaluation (atomic)
        std::copy(f.begin(), f.end(), out.begin() + static_cast<std::ptrdiff_t>(k * nf));
      }
    };
    const std::size_t t = std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), std::max<std::size_t>(n, 1));
    if (t <= 1) {
      work(0, n);
      return out;
    }
    std::vector<std::thread> pool;
    const std::size_t chunk = (n + t - 1) / t;
    for (std::size_t i = 0; i < t; ++i) {
      const std::size_t b = i * chunk, e = std::min(n, b + chunk);
      if (b < e) pool.emplace_back(work, b, e);
    }
    for (auto& th : pool) th.join();
    return out;
  }
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::basic; }
  std::string get_name() const { return "satlayout threaded batch evaluator"; }
};

unsigned pagmo_seed(std::uint64_t seed) { return static_cast<unsigned>(seed ^ (seed >> 32)); }

// One generation of the named algorithm per evolve() call; algorithms that
// adapt their parameters keep them between calls (memory = true).
pagmo::algorithm make_algorithm(const std::string& name, unsigned seed, const pagmo::bfe& bfe) {
  if (name == "de") return pagmo::algorithm(pagmo::de(1u, 0.8, 0.9, 2u, 0.0, 0.0, seed));
  if (name == "ga") return pagmo::algorithm(pagmo::sga(1u, 0.9, 1.0, 0.02, 1.0, 2u, "exponential", "polynomial", "tournament", seed));
  if (name == "sade") return pagmo::algorithm(pagmo::sade(1u, 2u, 1u, 0.0, 0.0, true, seed));
  if (name == "pso") {
    pagmo::pso_gen p(1u, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, true, seed);
    p.set_bfe(bfe);
    return pagmo::algorithm(p);
  }
  if (name == "cmaes") return pagmo::algorithm(pagmo::cmaes(1u, -1, -1, -1, -1, 0.5, 0.0, 0.0, true, true, seed));
  if (name == "nsga2") {
    pagmo::nsga2 a(1u, 0.95, 10.0, 0.01, 50.0, seed);
    a.set_bfe(bfe);
    return pagmo::algorithm(a);
  }
  throw std::invalid_argument(fmt::format("unknown algorithm '{}' (de, ga, sade, pso, cmaes, nsga2)", name));
}

int smallest_population(const std::string& name) {
  if (name == "sade") return 7;
  if (name == "nsga2") return 8;
  return 5;
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

double cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// NLopt Sbplx on the continuous genes, the face genes held at their values.
struct PolishData {
  const ThrusterDesignProblem* problem;
  std::vector<double> full;
  std::vector<int> free_index;
  int evaluations = 0;
  const std::function<bool()>* stop = nullptr;
  bool stopped = false;
};

double polish_objective(const std::vector<double>& y, std::vector<double>& /*grad*/, void* data) {
  auto* d = static_cast<PolishData*>(data);
  if (d->stop && *d->stop && (*d->stop)()) {
    d->stopped = true;
    throw nlopt::forced_stop();  // NLopt keeps the best point seen in y
  }
  for (std::size_t k = 0; k < y.size(); ++k) d->full[static_cast<std::size_t>(d->free_index[k])] = y[k];
  ++d->evaluations;
  return d->problem->fitness(d->full).front();
}

// The population size as run; throws std::invalid_argument for an unknown
// algorithm, one that does not fit the problem, or too small a population.
int checked_population(const ThrusterDesignProblem& problem, const ThrusterOptimizerOptions& options,
                       const std::vector<std::string>& names) {
  if (std::find(names.begin(), names.end(), options.algorithm) == names.end())
    throw std::invalid_argument(fmt::format("unknown algorithm '{}' (de, ga, sade, pso, cmaes, nsga2)", options.algorithm));
  const bool multi = problem.objectives() > 1;
  if (multi != (options.algorithm == "nsga2"))
    throw std::invalid_argument(multi ? "the pareto objective needs nsga2"
                                      : fmt::format("{} is for two objectives; use it with the pareto objective", options.algorithm));
  int pop_size = options.population;
  if (options.algorithm == "nsga2") pop_size = (pop_size + 3) / 4 * 4;  // nsga2 needs a multiple of 4
  if (pop_size < smallest_population(options.algorithm))
    throw std::invalid_argument(fmt::format("{} needs a population of at least {} (got {})", options.algorithm,
                                            smallest_population(options.algorithm), pop_size));
  if (options.generations < 1) throw std::invalid_argument("generations must be >= 1");
  return pop_size;
}

// The generations of one run: the population, its convergence record and,
// for one objective, the best individual ever seen (pagmo's champion does
// not survive algorithms that replace the whole population: sga, cmaes).
class Evolution {
 public:
  Evolution(const ThrusterDesignProblem& problem, const ThrusterOptimizerOptions& options, int pop_size,
            ThrusterOptimization& run)
      : options_(options),
        run_(run),
        multi_(problem.objectives() > 1),
        bfe_(ThreadedBatchEvaluator{options.threads}),
        pop_(initial_population(problem, pop_size)),
        algo_(make_algorithm(options.algorithm, pagmo_seed(options.seed), bfe_)) {
    record(0);
    remember_best();
  }

  // Evolves until the generation budget is spent or `stop` answers true.
  void run_generations() {
    for (int g = 1; g <= options_.generations; ++g) {
      if (options_.stop && options_.stop()) {
        run_.interrupted = true;
        break;
      }
      pop_ = algo_.evolve(pop_);
      remember_best();
      record(g);
    }
    run_.generations_completed = run_.history.back().generation;
    run_.evaluations = static_cast<long long>(pop_.get_problem().get_fevals());
  }

  const pagmo::population& population() const { return pop_; }
  const std::vector<double>& best_x() const { return best_x_; }
  double best_f() const { return best_f_; }

 private:
  // Seeds first (clamped into the design space), then random individuals.
  pagmo::population initial_population(const ThrusterDesignProblem& problem, int pop_size) const {
    const auto& seeds = problem.seeds();
    const std::size_t n_seeds = std::min(seeds.size(), static_cast<std::size_t>(pop_size));
    pagmo::population pop(pagmo::problem{PagmoDesignProblem{&problem}}, bfe_,
                          static_cast<pagmo::population::size_type>(pop_size - static_cast<int>(n_seeds)),
                          pagmo_seed(options_.seed));
    for (std::size_t k = 0; k < n_seeds; ++k) pop.push_back(seeds[k].x);
    return pop;
  }

  void record(int gen) {
    GenerationRecord r;
    r.generation = gen;
    const auto& f = pop_.get_f();
    std::vector<double> first(f.size());
    for (std::size_t k = 0; k < f.size(); ++k) first[k] = f[k][0];
    const double current_best = *std::min_element(first.begin(), first.end());
    r.best = run_.history.empty() ? current_best : std::min(run_.history.back().best, current_best);
    r.median = median_of(first);
    r.evaluations = static_cast<long long>(pop_.get_problem().get_fevals());
    run_.history.push_back(r);
    if (options_.on_generation) options_.on_generation(gen, r.best);
  }

  void remember_best() {
    if (multi_) return;
    const auto& f = pop_.get_f();
    const auto& x = pop_.get_x();
    for (std::size_t k = 0; k < f.size(); ++k)
      if (f[k][0] < best_f_) {
        best_f_ = f[k][0];
        best_x_ = x[k];
      }
  }

  const ThrusterOptimizerOptions& options_;
  ThrusterOptimization& run_;
  bool multi_;
  pagmo::bfe bfe_;
  pagmo::population pop_;
  pagmo::algorithm algo_;
  std::vector<double> best_x_;
  double best_f_ = INFINITY;
};

// pareto: the first non-dominated front of the final population, by on-time,
// into run.front; returns the written design, the feasible front point of
// least on-time (the fuel end of the front).
std::vector<double> pareto_front(const ThrusterDesignProblem& problem, const pagmo::population& pop,
                                 ThrusterOptimization& run) {
  const auto& f = pop.get_f();
  const auto& x = pop.get_x();
  const auto fronts = pagmo::fast_non_dominated_sorting(f);
  for (auto idx : std::get<0>(fronts).front()) {
    FrontPoint p;
    p.x = x[idx];
    const auto e = problem.evaluate(p.x, false);
    p.total_on_time = e.total_on_time;
    p.e_min = e.e_min;
    p.feasible = e.feasible;
    run.front.push_back(std::move(p));
  }
  std::sort(run.front.begin(), run.front.end(), [](const FrontPoint& a, const FrontPoint& b) {
    return a.total_on_time != b.total_on_time ? a.total_on_time < b.total_on_time : a.e_min < b.e_min;
  });
  run.front.erase(std::unique(run.front.begin(), run.front.end(),
                              [](const FrontPoint& a, const FrontPoint& b) { return a.x == b.x; }),
                  run.front.end());
  for (const auto& p : run.front)
    if (p.feasible) return p.x;
  return run.front.front().x;
}

// --polish: NLopt Sbplx on the continuous genes of best_x (faces held);
// best_x is replaced only when the polished point is better than best_f.
void polish_best(const ThrusterDesignProblem& problem, const ThrusterOptimizerOptions& options, double best_f,
                 std::vector<double>& best_x, ThrusterOptimization& run) {
  PolishData data{&problem, best_x, {}, 0, &options.stop};
  const auto& face_genes = problem.encoding().face_genes();
  for (int k = 0; k < problem.encoding().dimension(); ++k)
    if (std::find(face_genes.begin(), face_genes.end(), k) == face_genes.end()) data.free_index.push_back(k);
  std::vector<double> y, lo, hi;
  for (int k : data.free_index) {
    y.push_back(best_x[static_cast<std::size_t>(k)]);
    lo.push_back(problem.encoding().lower()[static_cast<std::size_t>(k)]);
    hi.push_back(problem.encoding().upper()[static_cast<std::size_t>(k)]);
  }
  if (y.empty()) return;
  nlopt::opt opt(nlopt::LN_SBPLX, static_cast<unsigned>(y.size()));
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_min_objective(polish_objective, &data);
  opt.set_maxeval(options.polish_evaluations);
  opt.set_xtol_rel(1e-10);
  double value = best_f;
  try {
    opt.optimize(y, value);
  } catch (const std::exception&) {
    // NLopt's round-off stops: the best point seen is in y.
  }
  for (std::size_t k = 0; k < y.size(); ++k) data.full[static_cast<std::size_t>(data.free_index[k])] = y[k];
  const double polished = problem.fitness(data.full).front();
  ++data.evaluations;
  run.polished = true;
  run.interrupted = data.stopped;
  run.polish_evaluations = data.evaluations;
  run.evaluations += data.evaluations;
  if (polished < best_f) {
    run.polish_gain = best_f - polished;
    best_x = data.full;
  }
}

}  // namespace

const std::vector<std::string>& thruster_algorithms() {
  static const std::vector<std::string> names{"de", "ga", "sade", "pso", "cmaes", "nsga2"};
  return names;
}

ThrusterOptimizerOptions optimizer_options_from(const thruster_design::DesignSpec& spec) {
  ThrusterOptimizerOptions o;
  o.algorithm = spec.optimizer.algorithm;
  o.seed = spec.optimizer.seed;
  o.threads = spec.optimizer.threads;
  o.population = spec.optimizer.population;
  o.generations = spec.optimizer.generations;
  o.polish = spec.optimizer.polish;
  o.polish_evaluations = spec.optimizer.polish_evaluations;
  return o;
}

ThrusterOptimization optimize_thrusters(const ThrusterDesignProblem& problem, const ThrusterOptimizerOptions& options) {
  const int pop_size = checked_population(problem, options, thruster_algorithms());
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = cpu_now();
  ThrusterOptimization run;
  run.algorithm = options.algorithm;
  run.seed = options.seed;
  run.population = pop_size;
  run.generations = options.generations;

  Evolution evolution(problem, options, pop_size, run);
  evolution.run_generations();
  const bool multi = problem.objectives() > 1;
  std::vector<double> best_x = multi ? pareto_front(problem, evolution.population(), run) : evolution.best_x();
  if (options.polish && !multi && !run.interrupted) polish_best(problem, options, evolution.best_f(), best_x, run);

  run.best_x = best_x;
  run.best = problem.evaluate(best_x, true);
  run.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  run.cpu_seconds = cpu_now() - cpu0;
  return run;
}

}  // namespace satlayout::optimize
