// resolve(): each auto value at the sizes where it changes, given values
// kept; problem_facts(); describe_default() and the docs that quote it.
#include <gtest/gtest.h>

#include "satlayout/io/spec_node.hpp"
#include "satlayout/layout/layout_spec_reader.hpp"
#include "satlayout/optimize/layout_algorithm_settings.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

using namespace satlayout;
using namespace satlayout::layout;

namespace {

constexpr bool kProducts = true, kMoments = false;

// The settings resolved for `parts` movable parts.
LayoutAlgorithmSettings at(std::size_t parts, bool products, const OptimizerSettings& given = {}) {
  return resolve(given, ProblemFacts{parts, products});
}

OptimizerSettings with(void (*change)(OptimizerSettings&)) {
  OptimizerSettings s;
  change(s);
  return s;
}

}  // namespace

TEST(ResolveLayoutSettings, SearchSettingsChangeAtManyParts) {
  const auto few = at(kManyParts - 1, kMoments), many = at(kManyParts, kMoments);
  EXPECT_EQ(few.local_evaluations, 400);
  EXPECT_EQ(few.screen_moves, 1);
  EXPECT_EQ(few.local_solver, LocalSolver::nlopt);
  EXPECT_EQ(few.refine_evaluations, 0);
  EXPECT_EQ(few.swap_tries, 0);
  EXPECT_EQ(few.anneal_violation_target, kViolationTarget);
  EXPECT_EQ(many.local_evaluations, 100);
  EXPECT_EQ(many.screen_moves, 8);
  EXPECT_EQ(many.local_solver, LocalSolver::lbfgspp);
  EXPECT_EQ(many.refine_evaluations, 400);
  EXPECT_EQ(many.swap_tries, 240);  // kSwapWork / parts
  EXPECT_EQ(many.anneal_violation_target, kLooseViolationTarget);
  EXPECT_EQ(at(150, kMoments).refine_evaluations, 400);
  // A products objective takes the settings of many parts at every size.
  const auto small_products = at(10, kProducts);
  EXPECT_EQ(small_products.screen_moves, 8);
  EXPECT_EQ(small_products.local_evaluations, 100);
  EXPECT_EQ(small_products.local_solver, LocalSolver::lbfgspp);
  EXPECT_EQ(small_products.refine_evaluations, 400);
  EXPECT_EQ(small_products.swap_tries, 480);
  EXPECT_EQ(small_products.anneal_violation_target, kViolationTarget);  // never loose on the products
  EXPECT_EQ(at(kManyParts, kProducts).anneal_violation_target, kViolationTarget);
  EXPECT_EQ(at(160, kMoments).anneal_violation_target, kLooseViolationTarget);
}

TEST(ResolveLayoutSettings, StallWindowAndPatience) {
  EXPECT_EQ(at(kManyParts - 1, kMoments).stall_window, 100);
  EXPECT_EQ(at(kManyParts, kMoments).stall_window, 100);
  EXPECT_EQ(at(150, kMoments).stall_window, 150);  // at least one step per movable part
  // Below kManyParts a products objective's window is kSmallProductsStallWork / parts.
  EXPECT_EQ(at(10, kProducts).stall_window, 350);
  EXPECT_EQ(at(kManyParts - 1, kProducts).stall_window, 184);
  EXPECT_EQ(at(kManyParts, kProducts).stall_window, 100);
  // From kRefineFullParts to below kLongDescentParts a products objective: kMidProductsStallWindow.
  EXPECT_EQ(at(kRefineFullParts - 1, kProducts).stall_window, 100);
  EXPECT_EQ(at(kRefineFullParts, kProducts).stall_window, static_cast<int>(kMidProductsStallWindow));
  EXPECT_EQ(at(kLongDescentParts - 1, kProducts).stall_window, static_cast<int>(kMidProductsStallWindow));
  EXPECT_EQ(at(kLongDescentParts, kProducts).stall_window, 100);
  EXPECT_EQ(at(kRefineFullParts, kMoments).stall_window, 100);
  // Patience outlasts the window of a small products objective, kPatience elsewhere.
  EXPECT_EQ(at(10, kProducts).patience, 450);
  EXPECT_EQ(at(kManyParts - 1, kProducts).patience, kPatience);  // 184 + 100 < 300
  EXPECT_EQ(at(kManyParts, kProducts).patience, kPatience);
  EXPECT_EQ(at(10, kMoments).patience, kPatience);
  EXPECT_EQ(at(10, kProducts, with([](OptimizerSettings& s) { s.stall_window = 600; })).patience, 700);
  EXPECT_EQ(at(10, kProducts, with([](OptimizerSettings& s) { s.patience = 40; })).patience, 40);
  EXPECT_EQ(at(10, kProducts, with([](OptimizerSettings& s) { s.stall_window = 0; })).stall_window, 0);
  EXPECT_EQ(at(150, kMoments, with([](OptimizerSettings& s) { s.stall_window = 0; })).stall_window, 0);
}

TEST(ResolveLayoutSettings, RefineWorkFollowsTheSize) {
  // kRefineWork x kRefineFullParts / parts² from kManyParts to kRefineFullParts, kRefineWork / parts from there;
  // below kManyParts (no stage) kRefineWork / parts.
  EXPECT_DOUBLE_EQ(at(kManyParts - 1, kMoments).refine_work, 3e7 / static_cast<double>(kManyParts - 1));
  EXPECT_EQ(at(kManyParts, kMoments).refine_work, 3e6);
  EXPECT_DOUBLE_EQ(at(30, kMoments).refine_work, 3e7 * 40 / 900);
  EXPECT_EQ(at(kRefineFullParts, kMoments).refine_work, 7.5e5);
  EXPECT_DOUBLE_EQ(at(kLongDescentParts, kProducts).refine_work, kRefineWork / static_cast<double>(kLongDescentParts));
  EXPECT_EQ(at(10, kProducts).refine_work, 3e7 * 40 / 100);
  // Twice that from kRefineFullParts to below kLongDescentParts on the products.
  EXPECT_DOUBLE_EQ(at(kRefineFullParts, kProducts).refine_work,
                   kRefineWork / static_cast<double>(kRefineFullParts) * kMidProductsRefineFactor);
  EXPECT_EQ(at(40, kMoments, with([](OptimizerSettings& s) { s.refine_work = 2e6; })).refine_work, 2e6);
  EXPECT_EQ(at(3, kMoments, with([](OptimizerSettings& s) { s.refine_evaluations = 50; })).refine_evaluations, 50);
}

TEST(ResolveLayoutSettings, LongDescentFromEightyParts) {
  EXPECT_EQ(at(kLongDescentParts - 1, kMoments).swap_tries, 60);
  EXPECT_EQ(at(kLongDescentParts - 1, kMoments).stall_tolerance, kStallTolerance);
  EXPECT_EQ(at(kManyParts, kMoments).stall_tolerance, kStallTolerance);
  // From kLongDescentParts on: a longer descent after a sooner stall.
  EXPECT_EQ(at(160, kProducts).swap_tries, 960);  // kLongDescentTries x parts
  EXPECT_EQ(at(80, kProducts).swap_tries, 480);
  EXPECT_DOUBLE_EQ(at(80, kProducts).stall_tolerance, 0.01);
  EXPECT_DOUBLE_EQ(at(160, kProducts).stall_tolerance, 0.02);
  // At the loose violation target (the moments' auto, or given) twice the
  // tolerance and a bound on the descent's work.
  EXPECT_EQ(at(160, kMoments).swap_tries, 480);
  EXPECT_EQ(at(80, kMoments).swap_tries, 960);
  EXPECT_DOUBLE_EQ(at(80, kMoments).stall_tolerance, 0.02);
  EXPECT_DOUBLE_EQ(at(160, kMoments).stall_tolerance, 0.04);
  const auto loose = with([](OptimizerSettings& s) { s.anneal_violation_target = 0.01; });
  EXPECT_DOUBLE_EQ(at(160, kProducts, loose).stall_tolerance, 0.04);
  EXPECT_EQ(at(160, kProducts, loose).swap_tries, 480);
  EXPECT_EQ(at(160, kMoments, with([](OptimizerSettings& s) { s.stall_tolerance = 0.005; })).stall_tolerance, 0.005);
  EXPECT_EQ(at(3, kMoments, with([](OptimizerSettings& s) { s.swap_tries = 7; })).swap_tries, 7);
  // Early rejection from kRejectEarlyParts on.
  EXPECT_EQ(at(kManyParts, kMoments).reject_early, 0);
  EXPECT_EQ(at(kRejectEarlyParts - 1, kMoments).reject_early, 0);
  EXPECT_EQ(at(kRejectEarlyParts, kMoments).reject_early, kRejectEarly);
  EXPECT_EQ(at(3, kMoments, with([](OptimizerSettings& s) { s.reject_early = 1.5; })).reject_early, 1.5);
}

TEST(ResolveLayoutSettings, DoubleExchangesBelowFortyPartsOnTheProducts) {
  EXPECT_EQ(at(kManyParts - 1, kProducts).swap_doubles, kSwapDoubles);
  EXPECT_EQ(at(kManyParts, kProducts).swap_doubles, kSwapDoubles);
  EXPECT_EQ(at(kRefineFullParts - 1, kProducts).swap_doubles, kSwapDoubles);
  EXPECT_EQ(at(kRefineFullParts, kProducts).swap_doubles, 0);
  EXPECT_EQ(at(kManyParts, kMoments).swap_doubles, 0);
  EXPECT_EQ(at(80, kMoments, with([](OptimizerSettings& s) { s.swap_doubles = 0.5; })).swap_doubles, 0.5);
  EXPECT_EQ(at(30, kProducts, with([](OptimizerSettings& s) { s.swap_doubles = 0; })).swap_doubles, 0);
}

TEST(ResolveLayoutSettings, RunsCandidatesAndChains) {
  using RC = std::pair<int, int>;
  auto rc = [](std::size_t parts, bool products, const OptimizerSettings& given = {}) {
    const auto s = at(parts, products, given);
    return RC(s.runs, s.candidates);
  };
  // Two runs of one candidate each from kManyParts to below kRefineFullParts
  // on the moments alone, else one run of two candidates.
  EXPECT_EQ(rc(kManyParts - 1, kMoments), RC(1, 2));
  EXPECT_EQ(rc(kManyParts, kMoments), RC(kSmallProblemRuns, 1));
  EXPECT_EQ(rc(kRefineFullParts - 1, kMoments), RC(2, 1));
  EXPECT_EQ(rc(kRefineFullParts, kMoments), RC(1, 2));
  EXPECT_EQ(rc(kManyParts, kProducts), RC(1, 2));
  // Runs given in that range get one candidate, elsewhere two; given candidates are kept.
  EXPECT_EQ(rc(30, kMoments, with([](OptimizerSettings& s) { s.runs = 1; })), RC(1, 2));
  EXPECT_EQ(rc(30, kMoments, with([](OptimizerSettings& s) { s.runs = 5; })), RC(5, 1));
  EXPECT_EQ(rc(30, kMoments, with([](OptimizerSettings& s) { s.candidates = 2; })), RC(2, 2));
  EXPECT_EQ(rc(10, kMoments, with([](OptimizerSettings& s) { s.runs = 4; })), RC(4, 2));
  EXPECT_EQ(rc(80, kMoments, with([](OptimizerSettings& s) { s.runs = 3, s.candidates = 4; })), RC(3, 4));
  EXPECT_EQ(rc(30, kProducts, with([](OptimizerSettings& s) { s.runs = 2; })), RC(2, 1));
  // Chains with one run: kProductsChains below kLongDescentParts on a
  // products objective, kSmallMomentsChains on the moments alone below
  // kManyParts, else one; with several runs one.
  auto chains = [](std::size_t parts, bool products, const OptimizerSettings& given = {}) {
    return at(parts, products, given).chains;
  };
  EXPECT_EQ(chains(3, kProducts), kProductsChains);
  EXPECT_EQ(chains(kManyParts - 1, kProducts), kProductsChains);
  EXPECT_EQ(chains(kManyParts, kProducts), kProductsChains);
  EXPECT_EQ(chains(kRefineFullParts, kProducts), kProductsChains);
  EXPECT_EQ(chains(kLongDescentParts - 1, kProducts), kProductsChains);
  EXPECT_EQ(chains(kLongDescentParts, kProducts), 1);
  EXPECT_EQ(chains(kManyParts - 1, kMoments), kSmallMomentsChains);
  EXPECT_EQ(chains(30, kMoments), 1);  // two runs
  EXPECT_EQ(chains(kRefineFullParts, kMoments), 1);
  EXPECT_EQ(chains(kRefineFullParts, kProducts, with([](OptimizerSettings& s) { s.runs = 3; })), 1);
  EXPECT_EQ(chains(5, kMoments, with([](OptimizerSettings& s) { s.runs = 10; })), 1);  // Teng's runs: one chain each
  EXPECT_EQ(chains(80, kMoments, with([](OptimizerSettings& s) { s.chains = 3; })), 3);
}

TEST(ResolveLayoutSettings, GivenValuesAndFixedFieldsAreKept) {
  OptimizerSettings given;
  given.seed = 42;
  given.iterations = 123;
  given.penalty_growth = 3;
  given.refine_cooling = 0.7;
  given.time_limit = 5;
  given.local_evaluations = 250;
  given.screen_moves = 1;
  given.local_solver = LocalSolver::nlopt;
  const auto s = at(kManyParts, kMoments, given);
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.iterations, 123);
  EXPECT_EQ(s.penalty_growth, 3);
  EXPECT_EQ(s.refine_cooling, 0.7);
  EXPECT_EQ(s.time_limit, 5);
  EXPECT_EQ(s.local_evaluations, 250);
  EXPECT_EQ(s.screen_moves, 1);
  EXPECT_EQ(s.local_solver, LocalSolver::nlopt);
  // Whatever the size, the resolved settings pass their own rules.
  for (std::size_t parts : {0, 1, 19, 20, 39, 40, 79, 80, 500})
    for (bool products : {kProducts, kMoments}) EXPECT_NO_THROW(validate(at(parts, products))) << parts;
}

// What the choices depend on: the parts that can move (a part whose
// position and angle are fixed does not count) and a weight on the products.
TEST(ResolveLayoutSettings, ProblemFactsCountTheMovableParts) {
  std::string yaml = "domains: [{face: f, z: 0, side: above, outline: {shape: circle, radius: 2}}]\ncomponents:\n";
  for (int k = 0; k < 5; ++k) {
    yaml += "  - {name: P" + std::to_string(k) + ", shape: cylinder, radius: 0.05, height: 0.1, mass: 1, face: f";
    if (k >= 3) yaml += ", fixed: true, position: [" + std::to_string(0.2 * k - 1.5) + ", 1.2]";
    yaml += "}\n";
  }
  const LayoutProblem moments(read_layout_spec(load_spec_text(yaml + "objective: moments\n", "m.yaml")));
  const ProblemFacts m = problem_facts(moments);
  EXPECT_EQ(m.movable_parts, 3u);
  EXPECT_FALSE(m.weighs_products);
  const LayoutProblem mixed(
      read_layout_spec(load_spec_text(yaml + "objective: {moments: 1, products: 0.1}\n", "p.yaml")));
  EXPECT_TRUE(problem_facts(mixed).weighs_products);
  EXPECT_EQ(resolve(OptimizerSettings{}, mixed).chains, kProductsChains);
}

TEST(DescribeDefault, EveryFieldHasItsDefaultInWords) {
  EXPECT_EQ(describe_default("stall_window"),
            "auto: max(100, movable parts); on a products objective at least 3500 / movable parts below 20 movable "
            "parts and at least 150 from 40 to 79");
  EXPECT_EQ(describe_default("stall_tolerance"),
            "auto: 1e-3 below 80 movable parts, from 80 movable parts x 1.25e-4 (x 2.5e-4 at the loose violation "
            "target, 0.01 or more)");
  EXPECT_EQ(describe_default("runs"), "auto: 2 from 20 to 39 movable parts on the moments alone, else 1");
  EXPECT_EQ(describe_default("time_limit"), "0");
  EXPECT_EQ(describe_default("penalty_max"), "1e12");
  EXPECT_EQ(describe_default("refine_cooling"), "0.3");
  EXPECT_EQ(describe_default("anneal_penalty_span"), "1e4");
  EXPECT_EQ(describe_default("refine_work"),
            "auto: 3e7 / movable parts from 40 movable parts on (2 times that from 40 to 79 on a products objective), "
            "1.2e9 / movable parts² below 40");
  for (const char* field : {"patience", "local_evaluations", "anneal_violation_target", "screen_moves", "candidates",
                            "chains", "local_solver", "refine_evaluations", "refine_work", "swap_tries",
                            "swap_doubles", "reject_early"})
    EXPECT_EQ(describe_default(field).rfind("auto: ", 0), 0u) << field;
  EXPECT_THROW(describe_default("tolerance"), std::invalid_argument);  // the problem's, not the algorithm's
  EXPECT_THROW(describe_default("stall"), std::invalid_argument);
}

// docs/layout.md's optimizer block states each default as the code has it.
TEST(DescribeDefault, TheInputDocsQuoteEveryDefault) {
  std::ifstream in(std::string(SATLAYOUT_SOURCE_DIR) + "/docs/layout.md");
  ASSERT_TRUE(in) << "docs/layout.md";
  std::stringstream text;
  text << in.rdbuf();
  const std::string docs = text.str();
  const auto block = docs.find("\noptimizer:");
  ASSERT_NE(block, std::string::npos);
  const OptimizerSettings given;
  for (const char* field :
       {"seed", "runs", "penalty_start", "penalty_growth", "penalty_max", "iterations", "patience",
        "local_evaluations", "anneal_violation_target", "anneal_penalty_span", "polish_rounds",
        "polish_evaluation_factor", "polish_margin", "polish_overlap", "dense_move_share", "similar_area",
        "screen_moves", "repair_iterations", "repair_patience", "repair_relocations", "refine_circles", "candidates",
        "chains", "local_solver", "time_limit", "max_evaluations", "stall_window", "stall_tolerance",
        "refine_evaluations", "refine_cooling", "refine_work", "swap_tries", "swap_similar_area", "swap_doubles",
        "reject_early"}) {
    const auto at = docs.find(std::string("\n  ") + field + ":", block);
    ASSERT_NE(at, std::string::npos) << field;
    const std::string line = docs.substr(at + 1, docs.find('\n', at + 1) - at - 1);
    const std::string d = describe_default(field);
    if (d.rfind("auto: ", 0) == 0) {
      EXPECT_NE(line.find(std::string(field) + ": auto"), std::string::npos) << line;
      EXPECT_NE(line.find("(" + d), std::string::npos) << line << "\nwants: (" << d;
    } else {
      EXPECT_EQ(line.rfind(std::string("  ") + field + ": " + d, 0), 0u) << line << "\nwants: " << d;
    }
  }
}
