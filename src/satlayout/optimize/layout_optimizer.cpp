#include "satlayout/optimize/layout_optimizer.hpp"

#include "satlayout/layout/layout_quantities.hpp"

#include "satlayout/optimize/annealing.hpp"
#include "satlayout/optimize/lbfgs.hpp"
#include "satlayout/optimize/ranked_descent.hpp"
#include "satlayout/optimize/stall_window.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <numbers>
#include <optional>
#include <thread>

#include <time.h>

#include <tbb/parallel_for.h>

namespace satlayout::layout {
namespace {

// Processor time of the calling thread [s]: a run stays on one thread, and
// std::clock would count the other runs' threads too.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The seed of chain k >= 1 of a run (splitmix64 of the run's seed and k):
// far from the seeds of the other runs (seed + 1, seed + 2, ...).
std::uint64_t chain_stream_seed(std::uint64_t seed, int k) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(k);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Polishes with a ten times wider margin after an exact check failed.
constexpr int kWidenedPolishes = 5;

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Moves that keep a dense layout dense, added to the problem's own
// (relocate anywhere, swap any two, jitter): a swap of two parts of similar
// footprint (area within `similar_area`) and a quarter turn of a part that
// may rotate. A swap of a large and a small part, or a relocation, opens a
// hole and a conflict at once; these do neither.
class DenseMoves {
 public:
  DenseMoves(const LayoutProblem& problem, double similar_area, double share)
      : problem_(problem), share_(share), partners_(problem.spec().components.size()) {
    const auto& parts = problem.spec().components;
    auto area = [](const Component& c) {
      return c.shape == ComponentShape::box ? c.size.x() * c.size.y() : std::numbers::pi * c.radius * c.radius;
    };
    for (std::size_t i = 0; i < parts.size(); ++i) {
      if (parts[i].position_fixed) continue;
      for (std::size_t j = 0; j < parts.size(); ++j) {
        if (j == i || parts[j].position_fixed || parts[j].domain != parts[i].domain) continue;
        const double ai = area(parts[i]), aj = area(parts[j]);
        if (std::abs(ai - aj) <= similar_area * std::max(ai, aj)) partners_[i].push_back(j);
      }
      if (!partners_[i].empty()) swappable_.push_back(i);
      if (parts[i].rotation != RotationMode::fixed && parts[i].shape == ComponentShape::box) turnable_.push_back(i);
    }
  }

  void operator()(Pose& q, Rng& rng) const {
    const double u = share_ > 0 ? uniform01(rng) : 1;
    if (u < 0.5 * share_ && !swappable_.empty()) {
      const std::size_t i = swappable_[uniform_index(rng, swappable_.size())];
      const std::size_t j = partners_[i][uniform_index(rng, partners_[i].size())];
      swap_positions(q, i, j);
      return;
    }
    if (u < share_ && !turnable_.empty()) {
      const std::size_t i = turnable_[uniform_index(rng, turnable_.size())];
      q[3 * i + 2] += (uniform01(rng) < 0.5 ? -0.5 : 0.5) * std::numbers::pi;
      return;
    }
    problem_.random_move(q, rng);
  }

  // Every swappable pair once (i < j).
  std::vector<std::pair<std::size_t, std::size_t>> swap_pairs() const {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    for (std::size_t i : swappable_)
      for (std::size_t j : partners_[i])
        if (i < j) out.emplace_back(i, j);
    return out;
  }

 private:
  const LayoutProblem& problem_;
  double share_;
  std::vector<std::vector<std::size_t>> partners_;
  std::vector<std::size_t> swappable_, turnable_;
};

}  // namespace

LayoutRun optimize_layout_run(const LayoutProblem& problem, std::uint64_t seed, const RunProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = thread_cpu_seconds();
  const auto& settings = problem.spec().settings;
  validate(settings);
  LayoutRun run;
  run.seed = seed;
  Rng rng(seed);
  // Settles may run on other threads (settings.candidates > 1): their
  // evaluations and processor time are summed here.
  std::mutex work_mutex;
  const auto run_thread = std::this_thread::get_id();
  double helper_cpu = 0;

  // Local search at weight r: L-BFGS over the continuous variables.
  // objective_weight 0: the constraints alone (the repair below).
  // bound < inf: the solve may give up once it will plainly not end below
  // it (settings.reject_early); it then returns +inf and q is not used.
  auto local_on = [&](const LayoutProblem& model, Pose& q, double r, int evaluations, double margin,
                      double objective_weight, double bound = std::numeric_limits<double>::infinity(),
                      long long* chain_evaluations = nullptr) {
    const double cpu0 = thread_cpu_seconds();
    std::vector<double> x;
    model.to_variables(q, x);
    const Pose base = q;
    optimize::LbfgsOptions opt;
    opt.max_evaluations = evaluations;
    opt.give_up_above = bound;
    opt.give_up_factor = settings.reject_early;
    optimize::validate(opt);
    const optimize::GradientFunction phi = [&](const std::vector<double>& xv, std::vector<double>& g) {
      return model.merit(xv, base, r, &g, margin, objective_weight);
    };
    optimize::LbfgsResult res;
    if (settings.local_solver != LocalSolver::lbfgspp) {  // nlopt (the problem resolved automatic)
      res = optimize::lbfgs_minimize(phi, x, model.lower_bounds(), model.upper_bounds(), opt);
    } else {
      // Unbounded: the domain term keeps the parts in their outlines; the
      // bounds are a net (docs/layout.md, "The local solver").
      model.clamp_to_bounds(x);
      res = optimize::lbfgs_minimize_unbounded(phi, x, opt);
      if (model.clamp_to_bounds(x)) {
        res.value = model.merit(x, base, r, nullptr, margin, objective_weight);
        ++res.evaluations;
      }
    }
    model.from_variables(x, q);
    const std::lock_guard lock(work_mutex);
    run.local_evaluations += res.evaluations;
    if (chain_evaluations) *chain_evaluations += res.evaluations;
    if (std::this_thread::get_id() != run_thread) helper_cpu += thread_cpu_seconds() - cpu0;
    return res.gave_up ? std::numeric_limits<double>::infinity() : res.value;
  };
  auto local = [&](Pose& q, double r, int evaluations, double margin, double objective_weight = 1,
                   double bound = std::numeric_limits<double>::infinity()) {
    return local_on(problem, q, r, evaluations, margin, objective_weight, bound);
  };

  // Global phase: `chains` annealing chains from their own starts, on the
  // cores at once; the refine stage, the swap descent and the polish go on
  // from the best. The weight grows (eq. 21) each epoch while a chain's best
  // layout still violates by more than anneal_violation_target (normalised).
  const double r_anneal_max = std::min(settings.penalty_max, settings.penalty_start * settings.anneal_penalty_span);
  const DenseMoves moves(problem, settings.similar_area, settings.dense_move_share);
  const std::function<void(Pose&, Rng&)> draw = [&](Pose& q, Rng& g) { moves(q, g); };
  // A screen's scores run on other threads too: their time is the run's.
  auto counted = [&](const std::function<double(const Pose&)>& score) {
    return [&, score](const Pose& q) {
      if (std::this_thread::get_id() == run_thread) return score(q);
      const double cpu0 = thread_cpu_seconds();
      const double v = score(q);
      const std::lock_guard lock(work_mutex);
      helper_cpu += thread_cpu_seconds() - cpu0;
      return v;
    };
  };
  const int chain_count = problem.has_moves() && settings.iterations > 0 ? settings.chains : 1;
  optimize::AnnealingOptions aopt;
  aopt.iterations = problem.has_moves() ? settings.iterations : 0;
  aopt.patience = settings.patience;
  // Chains side by side share the run's candidates (its cores); the stages
  // after them have them all.
  aopt.candidates = std::max(1, settings.candidates / chain_count);
  optimize::validate(aopt);
  // The caller's progress sees the steps of all chains and the lowest best
  // merit, one call at a time.
  std::mutex progress_mutex;
  std::vector<int> chain_steps(static_cast<std::size_t>(chain_count), 0);
  std::vector<double> chain_best(static_cast<std::size_t>(chain_count), std::numeric_limits<double>::infinity());
  struct Chain {
    Chain(std::size_t index, std::uint64_t seed, const OptimizerSettings& s)
        : index(index), rng(seed), r(s.penalty_start), stall(s.stall_window, s.stall_tolerance),
          screen_moves(s.screen_moves), settle_evaluations(s.local_evaluations) {}
    std::size_t index;
    Rng rng;
    double r;
    bool settled = false;  // the best layout violates by <= anneal_violation_target
    optimize::StallWindow stall;
    std::string stop_reason;
    int step_offset = 0;           // steps of the stage before the refine stage
    long long refine_budget = -1;  // L-BFGS evaluations the refine stage may reach (-1: not refining)
    long long evaluations = 0;     // L-BFGS evaluations of its settles
    int screen_moves, settle_evaluations;  // the refine stage changes both (settings.refine_evaluations)
    std::function<double(const Pose&)> screen_score;
    optimize::AnnealingHooks hooks;
    optimize::AnnealingResult result;
  };
  // Budgets (OptimizerSettings): polled after every step. The stops the
  // caller asked for: its own and the budgets (nullptr: none). While chains
  // run side by side each has its share of the evaluation limit, so that
  // where a chain stops does not depend on the other's pace.
  bool joined = chain_count == 1;
  auto asked_stop = [&](const Chain* c, int step, double best_merit) -> const char* {
    if (progress) {
      const std::lock_guard lock(progress_mutex);
      int total = step;
      double lowest = best_merit;
      if (c) {
        chain_steps[c->index] = step;
        chain_best[c->index] = std::min(chain_best[c->index], best_merit);
        total = 0;
        for (int k : chain_steps) total += k;
        lowest = *std::min_element(chain_best.begin(), chain_best.end());
      }
      if (!progress(total, lowest)) return "stopped";
    }
    if (settings.max_evaluations > 0) {
      const long long used = joined || !c ? run.local_evaluations : c->evaluations * chain_count;
      if (used >= settings.max_evaluations) return "evaluation_limit";
    }
    if (settings.time_limit > 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >= settings.time_limit)
      return "time_limit";
    return nullptr;
  };
  auto chain_local = [&](Chain& c, Pose& q, int evaluations, double bound = std::numeric_limits<double>::infinity()) {
    return local_on(problem, q, c.r, evaluations, 0, 1, bound, &c.evaluations);
  };
  std::vector<std::unique_ptr<Chain>> chains;
  for (int k = 0; k < chain_count; ++k) {
    // Chain 0 draws from the run's own stream (one chain: the run as it
    // always was); the others from streams of their own.
    const std::uint64_t chain_seed = k == 0 ? seed : chain_stream_seed(seed, k);
    chains.push_back(std::make_unique<Chain>(static_cast<std::size_t>(k), chain_seed, settings));
    Chain& c = *chains.back();
    auto& h = c.hooks;
    h.score = [&problem, &c](const std::vector<double>& q) { return problem.evaluate(q, c.r, nullptr); };
    c.screen_score = counted(h.score);
    h.move = [&](std::vector<double>& q, Rng& g) { optimize::screened_move(q, g, c.screen_moves, draw, c.screen_score); };
    h.settle = [&](std::vector<double>& q) { return chain_local(c, q, c.settle_evaluations); };
    if (settings.reject_early > 0)
      h.settle_below = [&](std::vector<double>& q, double bound) { return chain_local(c, q, c.settle_evaluations, bound); };
    h.rescale = [&](const std::vector<double>& best) {
      Evaluation e;
      problem.evaluate(best, c.r, nullptr, &e);
      c.settled = e.max_violation <= settings.anneal_violation_target;
      if (c.settled || c.r * settings.penalty_growth > r_anneal_max) return false;
      c.r *= settings.penalty_growth;
      return true;
    };
    h.progress = [&](int stage_step, double best_merit) {
      const int step = c.step_offset + stage_step;
      auto stop = [&](const char* why) {
        c.stop_reason = why;
        return false;
      };
      if (const char* why = asked_stop(&c, step, best_merit)) return stop(why);
      if (c.refine_budget >= 0 && c.evaluations >= c.refine_budget) return stop("refine_work");
      if (c.stall.stalled(step, best_merit, c.r) && c.settled) return stop("stall");
      return true;
    };
  }
  if (chain_count == 1) {  // on the run's thread, as its CPU time is counted
    Chain& c = *chains[0];
    c.result = optimize::anneal(problem.random_pose(rng), c.hooks, aopt, rng);
  } else {
    tbb::parallel_for(0, chain_count, [&](int k) {
      Chain& c = *chains[static_cast<std::size_t>(k)];
      Rng& g = k == 0 ? rng : c.rng;
      c.result = optimize::anneal(problem.random_pose(g), c.hooks, aopt, g);
    });
  }
  joined = true;
  // The best chain by its merit at the highest weight any reached (merits of
  // different weights do not compare), the first of equals.
  double r = 0;
  for (const auto& c : chains) r = std::max(r, c->r);
  std::size_t best_chain = 0;
  double best_merit = std::numeric_limits<double>::infinity();
  for (const auto& c : chains) {
    run.annealing_steps += c->result.steps;
    run.dropped_candidates += c->result.dropped;
    run.given_up_steps += c->result.given_up;
    const double m = problem.evaluate(c->result.best, r, nullptr);
    run.chains.push_back({c->result.steps, c->r, m});
    if (m < best_merit) {
      best_merit = m;
      best_chain = c->index;
    }
  }
  for (const auto& c : chains)
    if (c->stop_reason == "stopped" || c->stop_reason == "evaluation_limit" || c->stop_reason == "time_limit")
      chains[best_chain]->stop_reason = c->stop_reason;  // a stop asked of one is asked of the run
  run.best_chain = static_cast<int>(best_chain);
  Chain& winner = *chains[best_chain];
  Rng& winner_rng = best_chain == 0 ? rng : winner.rng;
  auto& result = winner.result;
  auto& hooks = winner.hooks;
  // Refine stage: from the best layout after a stall or patience stop, colder,
  // unscreened, with long local solves, within the iterations left.
  const bool stage_over =
      winner.stop_reason == "stall" || (winner.stop_reason.empty() && result.steps < aopt.iterations);
  if (settings.refine_evaluations > 0 && stage_over && result.temperature > 0) {
    winner.stop_reason.clear();
    winner.step_offset = result.steps;
    winner.stall.restart();
    winner.refine_budget =
        winner.evaluations +
        static_cast<long long>(std::ceil(settings.refine_work / static_cast<double>(problem.movable_parts())));
    winner.screen_moves = 1;
    winner.settle_evaluations = settings.refine_evaluations;
    optimize::AnnealingOptions ropt = aopt;
    ropt.iterations = aopt.iterations - result.steps;
    ropt.initial_temperature = result.temperature * settings.refine_cooling;
    ropt.candidates = settings.candidates;
    auto refined = optimize::anneal(result.best, hooks, ropt, winner_rng);
    run.refine_steps = refined.steps;
    run.annealing_steps += refined.steps;
    run.dropped_candidates += refined.dropped;
    run.given_up_steps += refined.given_up;
    // The stage settles its start again: keep the better of the two (at the current weight).
    if (problem.evaluate(refined.best, winner.r, nullptr) <= problem.evaluate(result.best, winner.r, nullptr))
      result.best = std::move(refined.best);
  }
  r = winner.r;
  std::string& stop_reason = winner.stop_reason;
  const int winner_steps = result.steps + run.refine_steps;
  run.stop_reason = !stop_reason.empty()                       ? stop_reason
                    : winner_steps >= aopt.iterations ? "iterations"
                                                             : "patience";

  // Swap descent: the annealing leaves parts of similar footprint in each
  // other's places where the objective wants them exchanged (a heavy part
  // outside a light one), a move its random draws rarely pick and its
  // Metropolis test, late in a run, rarely takes. Try those exchanges in the
  // order of their gain, each settled by a long local solve (docs/layout.md).
  // Not after a stop the caller or a budget asked for.
  const bool asked = stop_reason == "stopped" || stop_reason == "evaluation_limit" || stop_reason == "time_limit";
  if (settings.swap_tries > 0 && aopt.iterations > 0 && !asked) {
    const auto pairs = DenseMoves(problem, settings.swap_similar_area, 0).swap_pairs();
    const int swap_evaluations = settings.refine_evaluations > 0 ? settings.refine_evaluations : winner.settle_evaluations;
    // A gain below the inertia resolution of the geometric tolerance is none
    // (a products objective at its zero optimum has nothing left to gain).
    const double resolution = moment_resolution_base(problem.spec());
    // Double exchanges (settings.swap_doubles): two at once whose CoM shifts
    // about cancel, where each alone moves the CoM out of a tight box and
    // its settle cannot take that back among dense neighbours. They are
    // tried once no single exchange is left to try, so the descent's path
    // is the singles' one up to there. Ids: k < P a single exchange, P + a P
    // + b the double (a, b), the same in every ranking (a failed move is
    // not tried again).
    const std::size_t P = pairs.size();
    const double double_com_allowance =
        settings.swap_doubles > 0 ? settings.swap_doubles * problem.spec().com.tolerance.minCoeff() : -1;
    optimize::RankedDescentHooks dh;
    dh.rank = [&](const Pose& q) {
      const SwapObjectives f = problem.objective_after_swaps(q, pairs, double_com_allowance);
      const double below = f.now - std::max(resolution, 1e-9 * std::abs(f.now));
      // The single exchanges first, then the doubles, each in the order of their gain.
      std::vector<std::pair<double, std::size_t>> singles, doubles;  // (f after the move, id)
      for (std::size_t k = 0; k < P; ++k)
        if (f.after[k] < below) singles.emplace_back(f.after[k], k);
      for (const DoubleExchange& d : f.doubles)
        if (d.after < below) doubles.emplace_back(d.after, P + d.first * P + d.second);
      std::vector<std::size_t> ids;
      for (auto* moves : {&singles, &doubles}) {
        std::stable_sort(moves->begin(), moves->end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        for (const auto& m : *moves) ids.push_back(m.second);
      }
      return ids;
    };
    dh.apply = [&](Pose& q, std::size_t k) {
      if (k < P) {
        swap_positions(q, pairs[k].first, pairs[k].second);
        return;
      }
      const std::size_t a = (k - P) / P, b = (k - P) % P;
      swap_positions(q, pairs[a].first, pairs[a].second);
      swap_positions(q, pairs[b].first, pairs[b].second);
    };
    dh.settle = [&](Pose& q) { return local(q, r, swap_evaluations, 0); };
    // Early rejection: an exchange is taken only below the current merit, so
    // a settle plainly not going there can give up (as the annealing's do).
    if (settings.reject_early > 0)
      dh.settle_below = [&](Pose& q, double bound) { return local(q, r, swap_evaluations, 0, 1, bound); };
    const char* cut = nullptr;
    dh.progress = [&](int tries, double merit) {
      cut = asked_stop(nullptr, run.annealing_steps + tries, merit);
      return cut == nullptr;
    };
    optimize::RankedDescentOptions dopt;
    dopt.max_tries = settings.swap_tries;
    dopt.candidates = settings.candidates;
    const auto d = optimize::ranked_descent(result.best, problem.evaluate(result.best, r, nullptr), dh, dopt);
    result.best = d.best;
    run.swap_tries = d.tries;
    run.swaps = static_cast<int>(d.taken.size());
    run.double_swaps = static_cast<int>(std::count_if(d.taken.begin(), d.taken.end(), [&](std::size_t k) { return k >= P; }));
    run.given_up_swaps = d.given_up;
    run.dropped_candidates += d.dropped;
    if (cut) run.stop_reason = cut;
  }

  // Polish: grow r until the circles overlap by at most polish_overlap of
  // the tolerance and the other constraints hold with a small margin.
  Pose q = result.best;
  const double L = problem.length_scale();
  double margin = settings.polish_margin * settings.tolerance / L;
  Evaluation e;
  auto circle_feasible = [&](const Evaluation& ev) {
    return ev.max_overlap <= settings.polish_overlap * settings.tolerance && ev.max_other <= 0;
  };
  auto polish = [&](const LayoutProblem& p, Pose& pose, double& weight, Evaluation& ev) {
    for (int round = 0; round < settings.polish_rounds; ++round) {
      local_on(p, pose, weight, settings.polish_evaluation_factor * settings.local_evaluations, margin, 1);
      p.evaluate(pose, weight, nullptr, &ev, margin);
      if (circle_feasible(ev)) break;
      if (weight * settings.penalty_growth > settings.penalty_max) break;
      weight *= settings.penalty_growth;
    }
  };
  polish(problem, q, r, e);

  // Finer circles: the cover bulges up to circle_accuracy beyond each box,
  // room a dense layout may need. When the polish ends violated, polish
  // again on a cover refine_circles times finer (from the same weight). The
  // run goes on from that result whatever it is: the finer cover models the
  // same layout more closely, so the repair below works on it too.
  std::optional<LayoutProblem> fine;
  const LayoutProblem* model = &problem;
  if (!circle_feasible(e) && settings.refine_circles > 1) {
    LayoutSpec fine_spec = problem.spec();
    fine_spec.settings.circle_accuracy /= settings.refine_circles;
    fine.emplace(std::move(fine_spec));
    Pose fq = q;
    double fr = r;
    Evaluation fe;
    fine->evaluate(fq, fr, nullptr, &fe, margin);
    if (!circle_feasible(fe)) polish(*fine, fq, fr, fe);
    q = fq;
    r = fr;
    e = fe;
    model = &*fine;
  }

  // Repair: the polish ended with a violation (a dense layout whose
  // objective pulls parts into each other, or a wrong arrangement). Anneal on
  // the constraints alone (objective off, the polish margin on) from the
  // best layout until it is circle-feasible, restarting from the best with a
  // few parts relocated when a chain stalls; a final L-BFGS on the
  // constraints alone settles it. The exact check still decides.
  // `iterations: 0` (no annealing: the start layout polished only) turns
  // it off too.
  if (!circle_feasible(e) && settings.repair_iterations > 0 && aopt.iterations > 0) {
    // Σ max(0, g)² below which only sub-tolerance overlaps can remain.
    const double done = std::pow(settings.polish_overlap * settings.tolerance / L, 2);
    optimize::AnnealingHooks rh;
    rh.score = [&](const std::vector<double>& p) { return model->evaluate(p, 1, nullptr, nullptr, margin, 0); };
    const std::function<double(const Pose&)> repair_screen_score = counted(rh.score);
    rh.move = [&](std::vector<double>& p, Rng& g) {
      optimize::screened_move(p, g, settings.screen_moves, draw, repair_screen_score);
    };
    rh.settle = [&](std::vector<double>& p) { return local_on(*model, p, 1, settings.local_evaluations, margin, 0); };
    int used = 0;
    bool cut = false;  // the caller's progress asked to stop
    auto out_of_time = [&] {
      return settings.time_limit > 0 &&
             std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >= settings.time_limit;
    };
    rh.progress = [&](int, double best_merit) {
      ++used;
      if (progress && !progress(aopt.iterations + used, best_merit)) cut = true;
      if (cut || out_of_time()) return false;
      return best_merit > done && used < settings.repair_iterations;
    };
    Pose start = q;
    Pose best = q;
    double best_merit = rh.score(best);
    while (best_merit > done && used < settings.repair_iterations && !cut && !out_of_time()) {
      optimize::AnnealingOptions ropt;
      ropt.iterations = settings.repair_iterations - used;
      ropt.patience = settings.repair_patience;
      ropt.candidates = settings.candidates;
      const auto rr = optimize::anneal(start, rh, ropt, rng);
      run.repair_steps += rr.steps;
      if (rr.best_merit < best_merit) {
        best = rr.best;
        best_merit = rr.best_merit;
      }
      if (rr.steps == 0) break;
      // Restart from the best with a few parts moved elsewhere.
      start = best;
      for (int k = 0; k < settings.repair_relocations; ++k) problem.random_move(start, rng);
    }
    Pose fixed_q = best;
    local_on(*model, fixed_q, 1, settings.polish_evaluation_factor * settings.local_evaluations, margin, 0);
    Evaluation fe;
    model->evaluate(fixed_q, r, nullptr, &fe, margin);
    if (circle_feasible(fe) || fe.penalty_sum < e.penalty_sum) {
      q = fixed_q;
      e = fe;
    }
  }
  run.report = verify_layout(problem.spec(), q);
  // The smooth model's inertia angles are planar (they neglect the coupling
  // of the three planes: "Inertia angles" in docs/layout.md), so a layout it
  // finds feasible can fail the exact check by a small excess. Then polish
  // again from it with the margin of the constraints other than the
  // geometry ten times wider, a few times, and keep the first result the
  // exact check passes.
  for (int round = 1; round <= kWidenedPolishes && !run.report.feasible && circle_feasible(e); ++round) {
    margin *= 10;
    Pose wq = q;
    double wr = r;
    Evaluation we;
    polish(*model, wq, wr, we);
    if (!circle_feasible(we)) continue;
    VerificationReport check = verify_layout(problem.spec(), wq);
    if (!check.feasible) continue;
    q = std::move(wq);
    r = wr;
    e = we;
    run.report = std::move(check);
    run.widened_polishes = round;
  }
  run.circles = e;
  run.final_penalty = r;
  run.pose = q;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.cpu_seconds = thread_cpu_seconds() - c0 + helper_cpu;
  return run;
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
