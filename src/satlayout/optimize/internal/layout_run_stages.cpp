#include "satlayout/optimize/internal/layout_run_stages.hpp"

#include "satlayout/layout/layout_quantities.hpp"
#include "satlayout/optimize/lbfgs.hpp"
#include "satlayout/optimize/ranked_descent.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <numbers>

#include <time.h>

#include <tbb/parallel_for.h>

namespace satlayout::layout {
namespace {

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

double footprint_area(const Component& c) {
  return c.shape == ComponentShape::box ? c.size.x() * c.size.y() : std::numbers::pi * c.radius * c.radius;
}

// The hooks of chain c: its moves, settles, weight growth and stops.
void hook_chain(RunState& s, Chain& c) {
  const LayoutProblem& problem = s.problem;
  const LayoutAlgorithmSettings& settings = s.settings;
  auto& h = c.hooks;
  h.score = [&problem, &c](const std::vector<double>& q) { return problem.evaluate(q, c.r, nullptr); };
  c.screen_score = s.counted(h.score);
  h.move = [&s, &c](std::vector<double>& q, Rng& g) {
    optimize::screened_move(q, g, c.screen_moves, s.draw, c.screen_score);
  };
  auto settle = [&s, &c](std::vector<double>& q, double bound) {
    return local_solve(s, s.problem, q, c.r, c.settle_evaluations, 0, 1, bound, &c.evaluations);
  };
  h.settle = [settle](std::vector<double>& q) { return settle(q, std::numeric_limits<double>::infinity()); };
  if (settings.reject_early > 0) h.settle_below = settle;
  // The weight grows (eq. 21) each epoch while the chain's best layout still
  // violates by more than anneal_violation_target (normalised).
  const double r_max = std::min(settings.penalty_max, settings.penalty_start * settings.anneal_penalty_span);
  h.rescale = [&problem, &settings, &c, r_max](const std::vector<double>& best) {
    Evaluation e;
    problem.evaluate(best, c.r, nullptr, &e);
    c.settled = e.max_violation <= settings.anneal_violation_target;
    if (c.settled || c.r * settings.penalty_growth > r_max) return false;
    c.r *= settings.penalty_growth;
    return true;
  };
  h.progress = [&s, &c](int stage_step, double best_merit) {
    const int step = c.step_offset + stage_step;
    if (const auto why = asked_stop(s, &c, step, best_merit)) c.stop = why;
    else if (c.refine_budget >= 0 && c.evaluations >= c.refine_budget) c.stop = StopReason::refine_work;
    else if (c.stall.stalled(step, best_merit, c.r) && c.settled) c.stop = StopReason::stall;
    else return true;
    return false;
  };
}

}  // namespace

double thread_cpu_seconds() {
  // A run stays on one thread, and std::clock would count the other runs' threads too.
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

DenseMoves::DenseMoves(const LayoutProblem& problem, double similar_area, double share)
    : problem_(problem), share_(share), partners_(problem.spec().components.size()) {
  const auto& parts = problem.spec().components;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (parts[i].position_fixed) continue;
    for (std::size_t j = 0; j < parts.size(); ++j) {
      if (j == i || parts[j].position_fixed || parts[j].domain != parts[i].domain) continue;
      const double ai = footprint_area(parts[i]), aj = footprint_area(parts[j]);
      if (std::abs(ai - aj) <= similar_area * std::max(ai, aj)) partners_[i].push_back(j);
    }
    if (!partners_[i].empty()) swappable_.push_back(i);
    if (parts[i].rotation != RotationMode::fixed && parts[i].shape == ComponentShape::box) turnable_.push_back(i);
  }
}

void DenseMoves::operator()(Pose& q, Rng& rng) const {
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

std::vector<std::pair<std::size_t, std::size_t>> DenseMoves::swap_pairs() const {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i : swappable_)
    for (std::size_t j : partners_[i])
      if (i < j) out.emplace_back(i, j);
  return out;
}

RunState::RunState(const LayoutProblem& problem, const LayoutAlgorithmSettings& settings, std::uint64_t seed,
                   RunProgress progress)
    : problem(problem), settings(settings), progress(std::move(progress)), start(std::chrono::steady_clock::now()),
      start_cpu(thread_cpu_seconds()), rng(seed), moves(problem, settings.similar_area, settings.dense_move_share),
      draw([this](Pose& q, Rng& g) { moves(q, g); }), model(&problem) {
  validate(settings);
  run.seed = seed;
  annealing.iterations = problem.has_moves() ? settings.iterations : 0;
  annealing.patience = settings.patience;
}

double RunState::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::function<double(const Pose&)> RunState::counted(std::function<double(const Pose&)> score) {
  return [this, score = std::move(score)](const Pose& q) {
    if (std::this_thread::get_id() == run_thread) return score(q);
    const double cpu0 = thread_cpu_seconds();
    const double v = score(q);
    const std::lock_guard lock(work_mutex);
    helper_cpu += thread_cpu_seconds() - cpu0;
    return v;
  };
}

double local_solve(RunState& s, const LayoutProblem& model, Pose& q, double r, int evaluations, double margin,
                   double objective_weight, double bound, long long* chain_evaluations) {
  const double cpu0 = thread_cpu_seconds();
  std::vector<double> x;
  model.to_variables(q, x);
  const Pose base = q;
  optimize::LbfgsOptions opt;
  opt.max_evaluations = evaluations;
  opt.give_up_above = bound;
  opt.give_up_factor = s.settings.reject_early;
  optimize::validate(opt);
  const optimize::GradientFunction phi = [&](const std::vector<double>& xv, std::vector<double>& g) {
    return model.merit(xv, base, r, &g, margin, objective_weight);
  };
  optimize::LbfgsResult res;
  if (s.settings.local_solver == LocalSolver::nlopt) {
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
  const std::lock_guard lock(s.work_mutex);
  s.run.local_evaluations += res.evaluations;
  if (chain_evaluations) *chain_evaluations += res.evaluations;
  if (std::this_thread::get_id() != s.run_thread) s.helper_cpu += thread_cpu_seconds() - cpu0;
  return res.gave_up ? std::numeric_limits<double>::infinity() : res.value;
}

std::optional<StopReason> asked_stop(RunState& s, const Chain* c, int step, double best_merit) {
  if (s.progress) {
    const std::lock_guard lock(s.progress_mutex);
    int total = step;
    double lowest = best_merit;
    if (c) {
      s.chain_steps[c->index] = step;
      s.chain_best[c->index] = std::min(s.chain_best[c->index], best_merit);
      total = 0;
      for (int k : s.chain_steps) total += k;
      lowest = *std::min_element(s.chain_best.begin(), s.chain_best.end());
    }
    if (!s.progress(total, lowest)) return StopReason::stopped;
  }
  if (s.settings.max_evaluations > 0) {
    const long long chains = static_cast<long long>(s.chains.size());
    const long long used = s.joined || !c ? s.run.local_evaluations : c->evaluations * chains;
    if (used >= s.settings.max_evaluations) return StopReason::evaluation_limit;
  }
  if (s.settings.time_limit > 0 && s.seconds() >= s.settings.time_limit) return StopReason::time_limit;
  return std::nullopt;
}

void start_chains(RunState& s) {
  const int count = s.annealing.iterations > 0 ? s.settings.chains : 1;
  // Chains side by side share the run's candidates (its cores); the stages
  // after them have them all.
  s.annealing.candidates = std::max(1, s.settings.candidates / count);
  optimize::validate(s.annealing);
  s.chain_steps.assign(static_cast<std::size_t>(count), 0);
  s.chain_best.assign(static_cast<std::size_t>(count), std::numeric_limits<double>::infinity());
  s.joined = count == 1;
  s.chains.clear();
  for (int k = 0; k < count; ++k) {
    // Chain 0 draws from the run's own stream (one chain: the run as it
    // always was); the others from streams of their own.
    const std::uint64_t seed = k == 0 ? s.run.seed : chain_stream_seed(s.run.seed, k);
    s.chains.push_back(std::make_unique<Chain>(static_cast<std::size_t>(k), seed, s.settings));
    hook_chain(s, *s.chains.back());
  }
}

void anneal_chains(RunState& s) {
  auto anneal = [&](Chain& c) {
    Rng& g = s.chain_rng(c);
    c.result = optimize::anneal(s.problem.random_pose(g), c.hooks, s.annealing, g);
  };
  if (s.chains.size() == 1) {
    anneal(*s.chains[0]);  // on the run's thread, as its CPU time is counted
  } else {
    tbb::parallel_for(std::size_t{0}, s.chains.size(), [&](std::size_t k) { anneal(*s.chains[k]); });
  }
  s.joined = true;
}

void pick_best_chain(RunState& s) {
  // The best chain by its merit at the highest weight any reached (merits of
  // different weights do not compare), the first of equals.
  double r = 0;
  for (const auto& c : s.chains) r = std::max(r, c->r);
  double best_merit = std::numeric_limits<double>::infinity();
  for (const auto& c : s.chains) {
    s.run.annealing_steps += c->result.steps;
    s.run.dropped_candidates += c->result.dropped;
    s.run.given_up_steps += c->result.given_up;
    const double m = s.problem.evaluate(c->result.best, r, nullptr);
    s.run.chains.push_back({c->result.steps, c->r, m});
    if (m < best_merit) {
      best_merit = m;
      s.winner = c->index;
    }
  }
  for (const auto& c : s.chains)
    if (c->stop && asked_for(*c->stop)) s.chain().stop = c->stop;  // a stop asked of one is asked of the run
  s.run.best_chain = static_cast<int>(s.winner);
  s.pose = s.chain().result.best;
  s.r = s.chain().r;
}

void refine(RunState& s) {
  // From the best layout after a stall or patience stop: colder, unscreened,
  // with long local solves, within the iterations left.
  Chain& c = s.chain();
  const auto& result = c.result;
  const bool stage_over = c.stop == StopReason::stall || (!c.stop && result.steps < s.annealing.iterations);
  if (s.settings.refine_evaluations <= 0 || !stage_over || !(result.temperature > 0)) return;
  c.stop.reset();
  c.step_offset = result.steps;
  c.stall.restart();
  c.refine_budget = c.evaluations + static_cast<long long>(std::ceil(
                                        s.settings.refine_work / static_cast<double>(s.problem.movable_parts())));
  c.screen_moves = 1;
  c.settle_evaluations = s.settings.refine_evaluations;
  optimize::AnnealingOptions ropt = s.annealing;
  ropt.iterations = s.annealing.iterations - result.steps;
  ropt.initial_temperature = result.temperature * s.settings.refine_cooling;
  ropt.candidates = s.settings.candidates;
  auto refined = optimize::anneal(s.pose, c.hooks, ropt, s.chain_rng(c));
  s.run.refine_steps = refined.steps;
  s.run.annealing_steps += refined.steps;
  s.run.dropped_candidates += refined.dropped;
  s.run.given_up_steps += refined.given_up;
  s.r = c.r;
  // The stage settles its start again: keep the better of the two (at the current weight).
  if (s.problem.evaluate(refined.best, c.r, nullptr) <= s.problem.evaluate(s.pose, c.r, nullptr))
    s.pose = std::move(refined.best);
}

void end_annealing(RunState& s) {
  const Chain& c = s.chain();
  s.r = c.r;
  s.stop = c.stop;
  const int steps = c.result.steps + s.run.refine_steps;
  s.run.stop_reason = c.stop ? *c.stop : steps >= s.annealing.iterations ? StopReason::iterations : StopReason::patience;
}

void swap_descent(RunState& s) {
  // The annealing leaves parts of similar footprint in each other's places
  // where the objective wants them exchanged (a heavy part outside a light
  // one), a move its random draws rarely pick and its Metropolis test, late
  // in a run, rarely takes. Try those exchanges in the order of their gain,
  // each settled by a long local solve (docs/layout.md). Not after a stop
  // the caller or a budget asked for.
  const LayoutAlgorithmSettings& settings = s.settings;
  if (settings.swap_tries <= 0 || s.annealing.iterations <= 0 || (s.stop && asked_for(*s.stop))) return;
  const LayoutProblem& problem = s.problem;
  const auto pairs = DenseMoves(problem, settings.swap_similar_area, 0).swap_pairs();
  const int evaluations = settings.refine_evaluations > 0 ? settings.refine_evaluations : settings.local_evaluations;
  // A gain below the inertia resolution of the geometric tolerance is none
  // (a products objective at its zero optimum has nothing left to gain).
  const double resolution = moment_resolution_base(problem.spec());
  // Double exchanges (settings.swap_doubles): two at once whose CoM shifts
  // about cancel, where each alone moves the CoM out of a tight box and its
  // settle cannot take that back among dense neighbours. They are tried
  // once no single exchange is left to try, so the descent's path is the
  // singles' one up to there. Ids: k < P a single exchange, P + a P + b the
  // double (a, b), the same in every ranking (a failed move is not tried again).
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
  dh.settle = [&](Pose& q) { return local_solve(s, problem, q, s.r, evaluations, 0, 1); };
  // Early rejection: an exchange is taken only below the current merit, so
  // a settle plainly not going there can give up (as the annealing's do).
  if (settings.reject_early > 0)
    dh.settle_below = [&](Pose& q, double bound) { return local_solve(s, problem, q, s.r, evaluations, 0, 1, bound); };
  std::optional<StopReason> cut;
  dh.progress = [&](int tries, double merit) {
    cut = asked_stop(s, nullptr, s.run.annealing_steps + tries, merit);
    return !cut;
  };
  optimize::RankedDescentOptions dopt;
  dopt.max_tries = settings.swap_tries;
  dopt.candidates = settings.candidates;
  const auto d = optimize::ranked_descent(s.pose, problem.evaluate(s.pose, s.r, nullptr), dh, dopt);
  s.pose = d.best;
  s.run.swap_tries = d.tries;
  s.run.swaps = static_cast<int>(d.taken.size());
  s.run.double_swaps = static_cast<int>(std::count_if(d.taken.begin(), d.taken.end(), [&](std::size_t k) { return k >= P; }));
  s.run.given_up_swaps = d.given_up;
  s.run.dropped_candidates += d.dropped;
  if (cut) s.run.stop_reason = *cut;
}

bool circle_feasible(const RunState& s, const Evaluation& e) {
  const double tolerance = s.problem.spec().tolerance;
  return e.max_overlap <= s.settings.polish_overlap * tolerance && e.max_other <= 0;
}

void polish_on(RunState& s, const LayoutProblem& model, Pose& pose, double& weight, Evaluation& e) {
  const LayoutAlgorithmSettings& settings = s.settings;
  for (int round = 0; round < settings.polish_rounds; ++round) {
    local_solve(s, model, pose, weight, settings.polish_evaluation_factor * settings.local_evaluations, s.margin, 1);
    model.evaluate(pose, weight, nullptr, &e, s.margin);
    if (circle_feasible(s, e)) break;
    if (weight * settings.penalty_growth > settings.penalty_max) break;
    weight *= settings.penalty_growth;
  }
}

void polish(RunState& s) {
  // Grow r until the circles overlap by at most polish_overlap of the
  // tolerance and the other constraints hold with a small margin.
  s.margin = s.settings.polish_margin * s.problem.spec().tolerance / s.problem.length_scale();
  s.model = &s.problem;
  polish_on(s, s.problem, s.pose, s.r, s.circles);
  // Finer circles: the cover bulges up to circle_accuracy beyond each box,
  // room a dense layout may need. When the polish ends violated, polish
  // again on a cover refine_circles times finer (from the same weight). The
  // run goes on from that result whatever it is: the finer cover models the
  // same layout more closely, so the repair works on it too.
  if (circle_feasible(s, s.circles) || s.settings.refine_circles <= 1) return;
  LayoutSpec fine_spec = s.problem.spec();
  fine_spec.circle_accuracy /= s.settings.refine_circles;
  s.fine.emplace(std::move(fine_spec));
  s.fine->evaluate(s.pose, s.r, nullptr, &s.circles, s.margin);
  if (!circle_feasible(s, s.circles)) polish_on(s, *s.fine, s.pose, s.r, s.circles);
  s.model = &*s.fine;
}

void repair(RunState& s) {
  // The polish ended with a violation (a dense layout whose objective pulls
  // parts into each other, or a wrong arrangement). Anneal on the
  // constraints alone (objective off, the polish margin on) from the layout
  // until it is circle-feasible, restarting from the best with a few parts
  // relocated when a chain stalls; a final L-BFGS on the constraints alone
  // settles it. The exact check still decides. `iterations: 0` (no
  // annealing: the start layout polished only) turns it off too.
  const LayoutAlgorithmSettings& settings = s.settings;
  if (circle_feasible(s, s.circles) || settings.repair_iterations <= 0 || s.annealing.iterations <= 0) return;
  const LayoutProblem& model = *s.model;
  // Σ max(0, g)² below which only sub-tolerance overlaps can remain.
  const double done = std::pow(settings.polish_overlap * s.problem.spec().tolerance / s.problem.length_scale(), 2);
  const double margin = s.margin;
  optimize::AnnealingHooks rh;
  rh.score = [&](const std::vector<double>& p) { return model.evaluate(p, 1, nullptr, nullptr, margin, 0); };
  const std::function<double(const Pose&)> screen_score = s.counted(rh.score);
  rh.move = [&](std::vector<double>& p, Rng& g) {
    optimize::screened_move(p, g, settings.screen_moves, s.draw, screen_score);
  };
  rh.settle = [&](std::vector<double>& p) { return local_solve(s, model, p, 1, settings.local_evaluations, margin, 0); };
  int used = 0;
  bool cut = false;  // the caller's progress asked to stop
  auto out_of_time = [&] { return settings.time_limit > 0 && s.seconds() >= settings.time_limit; };
  rh.progress = [&](int, double best_merit) {
    ++used;
    if (s.progress && !s.progress(s.annealing.iterations + used, best_merit)) cut = true;
    if (cut || out_of_time()) return false;
    return best_merit > done && used < settings.repair_iterations;
  };
  Pose start = s.pose;
  Pose best = s.pose;
  double best_merit = rh.score(best);
  while (best_merit > done && used < settings.repair_iterations && !cut && !out_of_time()) {
    optimize::AnnealingOptions ropt;
    ropt.iterations = settings.repair_iterations - used;
    ropt.patience = settings.repair_patience;
    ropt.candidates = settings.candidates;
    const auto rr = optimize::anneal(start, rh, ropt, s.rng);
    s.run.repair_steps += rr.steps;
    if (rr.best_merit < best_merit) {
      best = rr.best;
      best_merit = rr.best_merit;
    }
    if (rr.steps == 0) break;
    // Restart from the best with a few parts moved elsewhere.
    start = best;
    for (int k = 0; k < settings.repair_relocations; ++k) s.problem.random_move(start, s.rng);
  }
  local_solve(s, model, best, 1, settings.polish_evaluation_factor * settings.local_evaluations, margin, 0);
  Evaluation e;
  model.evaluate(best, s.r, nullptr, &e, margin);
  if (circle_feasible(s, e) || e.penalty_sum < s.circles.penalty_sum) {
    s.pose = std::move(best);
    s.circles = e;
  }
}

void verify(RunState& s) {
  s.run.report = verify_layout(s.problem.spec(), s.pose);
  // The smooth model's inertia angles are planar (they neglect the coupling
  // of the three planes: "Inertia angles" in docs/layout.md), so a layout it
  // finds feasible can fail the exact check by a small excess. Then polish
  // again from it with the margin of the constraints other than the
  // geometry ten times wider, a few times, and keep the first result the
  // exact check passes.
  for (int round = 1; round <= kWidenedPolishes && !s.run.report.feasible && circle_feasible(s, s.circles); ++round) {
    s.margin *= 10;
    Pose q = s.pose;
    double r = s.r;
    Evaluation e;
    polish_on(s, *s.model, q, r, e);
    if (!circle_feasible(s, e)) continue;
    VerificationReport check = verify_layout(s.problem.spec(), q);
    if (!check.feasible) continue;
    s.pose = std::move(q);
    s.r = r;
    s.circles = e;
    s.run.report = std::move(check);
    s.run.widened_polishes = round;
  }
}

LayoutRun finish(RunState& s) {
  s.run.circles = s.circles;
  s.run.final_penalty = s.r;
  s.run.pose = s.pose;
  s.run.seconds = s.seconds();
  s.run.cpu_seconds = thread_cpu_seconds() - s.start_cpu + s.helper_cpu;
  return std::move(s.run);
}

}  // namespace satlayout::layout
