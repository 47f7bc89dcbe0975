#include "satlayout/optimize/layout_algorithm_settings.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <map>
#include <stdexcept>

namespace satlayout::layout {
namespace {

// A number as docs/layout.md writes it: the shorter of its fixed and
// scientific forms, each the shortest that reads back (3e7, 1.2e9, 1e-3,
// 0.01, 1.25e-4, 0.3).
std::string short_number(double x) {
  auto form = [x](std::chars_format f) {
    char buf[64];
    const auto end = std::to_chars(buf, buf + sizeof buf, x, f).ptr;
    std::string s(buf, end);
    if (const auto e = s.find('e'); e != std::string::npos) {  // 1e+07 -> 1e7, 1e-03 -> 1e-3
      std::size_t digits = e + 1;
      const bool negative = s[digits] == '-';
      if (s[digits] == '+' || negative) s.erase(digits, negative ? 0 : 1);
      digits += negative ? 1 : 0;
      while (s.size() > digits + 1 && s[digits] == '0') s.erase(digits, 1);
    }
    return s;
  };
  const std::string fixed = form(std::chars_format::fixed), scientific = form(std::chars_format::scientific);
  return scientific.size() < fixed.size() ? scientific : fixed;
}

// The auto rules in words, from the constants resolve() uses.
std::map<std::string_view, std::string> auto_rules() {
  const auto n = [](double x) { return short_number(x); };
  const std::size_t below_long = kLongDescentParts - 1;
  return {
      {"runs", fmt::format("{} from {} to {} movable parts on the moments alone, else 1", kSmallProblemRuns, kManyParts,
                           kRefineFullParts - 1)},
      {"patience", fmt::format("{}; on a products objective below {} movable parts the stall window + {}, at least {}",
                               kPatience, kManyParts, kSmallProductsPatienceMargin, kPatience)},
      {"local_evaluations",
       fmt::format("{} below {} movable parts on the moments alone, else {}", kLongSolve, kManyParts, kShortSolve)},
      {"anneal_violation_target", fmt::format("{} from {} movable parts on the moments alone, else {}",
                                              n(kLooseViolationTarget), kManyParts, n(kViolationTarget))},
      {"screen_moves", fmt::format("1 below {} movable parts on the moments alone, else {}", kManyParts, kScreenMoves)},
      {"candidates", fmt::format("1 for several runs below {} movable parts (from {} on the moments alone), else 2",
                                 kRefineFullParts, kManyParts)},
      {"chains", fmt::format("with one run, {} below {} movable parts on a products objective, {} below {} on the "
                             "moments alone, else 1",
                             kProductsChains, kLongDescentParts, kSmallMomentsChains, kManyParts)},
      {"local_solver", fmt::format("nlopt below {} movable parts on the moments alone, else lbfgspp", kManyParts)},
      {"stall_window", fmt::format("max({}, movable parts); on a products objective at least {} / movable parts below "
                                   "{} movable parts and at least {} from {} to {}",
                                   kStallWindow, kSmallProductsStallWork, kManyParts, kMidProductsStallWindow,
                                   kRefineFullParts, below_long)},
      {"stall_tolerance", fmt::format("{} below {} movable parts, from {} movable parts x {} (x {} at the loose "
                                      "violation target, {} or more)",
                                      n(kStallTolerance), kLongDescentParts, kLongDescentParts, n(kStallTolerancePerPart),
                                      n(kLooseStallTolerancePerPart), n(kLooseViolationTarget))},
      {"refine_evaluations",
       fmt::format("0 (no refine stage) below {} movable parts on the moments alone, else {}", kManyParts, kLongSolve)},
      {"refine_work", fmt::format("{} / movable parts from {} movable parts on ({} times that from {} to {} on a "
                                  "products objective), {} / movable parts² below {}",
                                  n(kRefineWork), kRefineFullParts, n(kMidProductsRefineFactor), kRefineFullParts,
                                  below_long, n(kRefineWork * kRefineFullParts), kRefineFullParts)},
      {"swap_tries", fmt::format("0 below {} movable parts on the moments alone, else {} / movable parts; from {} "
                                 "movable parts {} x movable parts ({} / movable parts at the loose violation target)",
                                 kManyParts, kSwapWork, kLongDescentParts, kLongDescentTries, kLooseDescentWork)},
      {"swap_doubles",
       fmt::format("{} below {} movable parts on a products objective, else 0", n(kSwapDoubles), kRefineFullParts)},
      {"reject_early", fmt::format("0 below {} movable parts, {} from {}", kRejectEarlyParts, n(kRejectEarly),
                                   kRejectEarlyParts)},
  };
}

// The fields that are never auto, with their default values.
std::map<std::string_view, std::string> fixed_defaults() {
  const OptimizerFixedSettings d;
  const auto n = [](double x) { return short_number(x); };
  return {{"seed", std::to_string(d.seed)},
          {"penalty_start", n(d.penalty_start)},
          {"penalty_growth", n(d.penalty_growth)},
          {"penalty_max", n(d.penalty_max)},
          {"iterations", std::to_string(d.iterations)},
          {"anneal_penalty_span", n(d.anneal_penalty_span)},
          {"polish_rounds", std::to_string(d.polish_rounds)},
          {"polish_evaluation_factor", std::to_string(d.polish_evaluation_factor)},
          {"polish_margin", n(d.polish_margin)},
          {"polish_overlap", n(d.polish_overlap)},
          {"dense_move_share", n(d.dense_move_share)},
          {"similar_area", n(d.similar_area)},
          {"repair_iterations", std::to_string(d.repair_iterations)},
          {"repair_patience", std::to_string(d.repair_patience)},
          {"repair_relocations", std::to_string(d.repair_relocations)},
          {"refine_circles", std::to_string(d.refine_circles)},
          {"time_limit", n(d.time_limit)},
          {"max_evaluations", std::to_string(d.max_evaluations)},
          {"refine_cooling", n(d.refine_cooling)},
          {"swap_similar_area", n(d.swap_similar_area)}};
}

}  // namespace

ProblemFacts problem_facts(const LayoutProblem& problem) {
  return {problem.movable_parts(), problem.spec().objective.w_products != 0};
}

LayoutAlgorithmSettings resolve(const OptimizerSettings& given, const ProblemFacts& facts) {
  LayoutAlgorithmSettings s;
  static_cast<OptimizerFixedSettings&>(s) = given;
  const std::size_t parts = facts.movable_parts;
  const std::size_t divisor = std::max<std::size_t>(1, parts);
  const bool moments_only = !facts.weighs_products;
  const bool many = parts >= kManyParts || !moments_only;
  const bool small_products = !moments_only && parts < kManyParts;
  const bool mid_products = !moments_only && parts >= kRefineFullParts && parts < kLongDescentParts;
  const bool long_descent = parts >= kLongDescentParts;
  const bool short_runs = many && parts < kRefineFullParts;

  s.local_evaluations = given.local_evaluations.value_or(many ? kShortSolve : kLongSolve);
  s.screen_moves = given.screen_moves.value_or(many ? kScreenMoves : 1);
  s.local_solver = given.local_solver.value_or(many ? LocalSolver::lbfgspp : LocalSolver::nlopt);
  const std::size_t work_window = small_products ? kSmallProductsStallWork / divisor
                                  : mid_products ? kMidProductsStallWindow
                                                 : 0;
  s.stall_window = given.stall_window.value_or(static_cast<int>(std::max({kStallWindow, parts, work_window})));
  s.patience = given.patience.value_or(
      small_products ? std::max(kPatience, s.stall_window + kSmallProductsPatienceMargin) : kPatience);
  s.refine_evaluations = given.refine_evaluations.value_or(many ? kLongSolve : 0);
  // Below kManyParts the stage does not run; its value stays kRefineWork / parts.
  const double p = static_cast<double>(divisor);
  const double more = !many         ? 1.0
                      : mid_products ? kMidProductsRefineFactor
                                     : std::max(1.0, static_cast<double>(kRefineFullParts) / p);
  s.refine_work = given.refine_work.value_or(kRefineWork / p * more);
  s.anneal_violation_target =
      given.anneal_violation_target.value_or(many && moments_only ? kLooseViolationTarget : kViolationTarget);
  const bool loose = s.anneal_violation_target >= kLooseViolationTarget;
  const double per_part = loose ? kLooseStallTolerancePerPart : kStallTolerancePerPart;
  s.stall_tolerance =
      given.stall_tolerance.value_or(long_descent ? per_part * static_cast<double>(parts) : kStallTolerance);
  s.swap_tries = given.swap_tries.value_or(
      long_descent ? static_cast<int>(loose ? kLooseDescentWork / divisor : kLongDescentTries * parts)
      : many       ? static_cast<int>(kSwapWork / divisor)
                   : 0);
  s.reject_early = given.reject_early.value_or(parts >= kRejectEarlyParts ? kRejectEarly : 0);
  s.swap_doubles = given.swap_doubles.value_or(short_runs && !moments_only ? kSwapDoubles : 0);
  s.runs = given.runs.value_or(short_runs && moments_only ? kSmallProblemRuns : 1);
  s.candidates = given.candidates.value_or(short_runs && s.runs > 1 ? 1 : 2);
  s.chains = given.chains.value_or(s.runs != 1                                     ? 1
                                   : (short_runs && !moments_only) || mid_products ? kProductsChains
                                   : !many                                         ? kSmallMomentsChains
                                                                                   : 1);
  return s;
}

LayoutAlgorithmSettings resolve(const OptimizerSettings& settings, const LayoutProblem& problem) {
  return resolve(settings, problem_facts(problem));
}

std::string describe_default(std::string_view field) {
  static const auto rules = auto_rules();
  static const auto fixed = fixed_defaults();
  if (const auto it = rules.find(field); it != rules.end()) return "auto: " + it->second;
  if (const auto it = fixed.find(field); it != fixed.end()) return it->second;
  throw std::invalid_argument(fmt::format("describe_default: '{}' is no optimizer setting", field));
}

}  // namespace satlayout::layout
