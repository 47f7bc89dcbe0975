// validate() of the algorithm's settings (layout/optimizer_settings): in
// both forms, each rule naming its field, an auto field passing; the reader
// reports a broken rule at its line; the local solver's one name table.
#include <gtest/gtest.h>

#include "satlayout/core/error.hpp"
#include "satlayout/io/spec_node.hpp"
#include "satlayout/layout/layout_spec_reader.hpp"
#include "satlayout/layout/optimizer_settings.hpp"

#include <cmath>
#include <functional>
#include <string>
#include <vector>

using namespace satlayout;
using namespace satlayout::layout;

namespace {

// validate(s) throws naming `key` (the key path) and a rule containing `rule_part`.
template <class Settings>
void expect_invalid(const Settings& s, const std::string& key, const std::string& rule_part) {
  try {
    validate(s);
    ADD_FAILURE() << "accepted; expected " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, key) << e.what();
    EXPECT_NE(e.rule().find(rule_part), std::string::npos) << e.what();
  }
}

struct Broken {
  std::string key, rule;
  std::function<void(OptimizerSettings&)> change;
};

// One broken field at a time; every rule of validate() once.
std::vector<Broken> broken_fields() {
  return {
      {"optimizer.runs", "[1, 10000]", [](OptimizerSettings& s) { s.runs = 0; }},
      {"optimizer.runs", "[1, 10000]", [](OptimizerSettings& s) { s.runs = 10001; }},
      {"optimizer.patience", "at least 1", [](OptimizerSettings& s) { s.patience = 0; }},
      {"optimizer.local_evaluations", "at least 10", [](OptimizerSettings& s) { s.local_evaluations = 9; }},
      {"optimizer.anneal_violation_target", "positive", [](OptimizerSettings& s) { s.anneal_violation_target = 0; }},
      {"optimizer.screen_moves", "[1, 1000]", [](OptimizerSettings& s) { s.screen_moves = 0; }},
      {"optimizer.chains", "[1, 64]", [](OptimizerSettings& s) { s.chains = 65; }},
      {"optimizer.candidates", "[1, 64]", [](OptimizerSettings& s) { s.candidates = 0; }},
      {"optimizer.stall_window", "at least 0", [](OptimizerSettings& s) { s.stall_window = -1; }},
      {"optimizer.stall_tolerance", "[0, 1)", [](OptimizerSettings& s) { s.stall_tolerance = 1; }},
      {"optimizer.refine_evaluations", "at least 0", [](OptimizerSettings& s) { s.refine_evaluations = -1; }},
      {"optimizer.refine_work", "positive", [](OptimizerSettings& s) { s.refine_work = 0; }},
      {"optimizer.swap_tries", "at least 0", [](OptimizerSettings& s) { s.swap_tries = -1; }},
      {"optimizer.reject_early", "finite", [](OptimizerSettings& s) { s.reject_early = HUGE_VAL; }},
      {"optimizer.swap_doubles", "at least 0", [](OptimizerSettings& s) { s.swap_doubles = -0.5; }},
      {"optimizer.penalty_start", "positive", [](OptimizerSettings& s) { s.penalty_start = 0; }},
      {"optimizer.penalty_growth", "greater than 1", [](OptimizerSettings& s) { s.penalty_growth = 1; }},
      {"optimizer.penalty_max", "penalty_start", [](OptimizerSettings& s) { s.penalty_max = 1; }},
      {"optimizer.iterations", "at least 0", [](OptimizerSettings& s) { s.iterations = -1; }},
      {"optimizer.anneal_penalty_span", "at least 1", [](OptimizerSettings& s) { s.anneal_penalty_span = 0.5; }},
      {"optimizer.polish_rounds", "at least 1", [](OptimizerSettings& s) { s.polish_rounds = 0; }},
      {"optimizer.polish_evaluation_factor", "at least 1", [](OptimizerSettings& s) { s.polish_evaluation_factor = 0; }},
      {"optimizer.polish_margin", "negative", [](OptimizerSettings& s) { s.polish_margin = -0.1; }},
      {"optimizer.polish_overlap", "(0, 1]", [](OptimizerSettings& s) { s.polish_overlap = 2; }},
      {"optimizer.dense_move_share", "[0, 1]", [](OptimizerSettings& s) { s.dense_move_share = 1.5; }},
      {"optimizer.similar_area", "[0, 1)", [](OptimizerSettings& s) { s.similar_area = 1; }},
      {"optimizer.repair_iterations", "at least 0", [](OptimizerSettings& s) { s.repair_iterations = -1; }},
      {"optimizer.repair_patience", "at least 1", [](OptimizerSettings& s) { s.repair_patience = 0; }},
      {"optimizer.repair_relocations", "at least 0", [](OptimizerSettings& s) { s.repair_relocations = -1; }},
      {"optimizer.refine_circles", "[1, 16]", [](OptimizerSettings& s) { s.refine_circles = 17; }},
      {"optimizer.time_limit", "negative", [](OptimizerSettings& s) { s.time_limit = -1; }},
      {"optimizer.max_evaluations", "negative", [](OptimizerSettings& s) { s.max_evaluations = -1; }},
      {"optimizer.refine_cooling", "(0, 1]", [](OptimizerSettings& s) { s.refine_cooling = 0; }},
      {"optimizer.swap_similar_area", "[0, 1)", [](OptimizerSettings& s) { s.swap_similar_area = 1; }},
  };
}

}  // namespace

TEST(OptimizerSettings, DefaultsAreValidAndAutoPasses) {
  const OptimizerSettings given;
  EXPECT_NO_THROW(validate(given));
  EXPECT_FALSE(given.runs);  // auto
  EXPECT_FALSE(given.local_solver);
  EXPECT_EQ(given.iterations, 3000);
}

TEST(OptimizerSettings, EachBrokenFieldIsNamedWithItsRule) {
  for (const auto& b : broken_fields()) {
    OptimizerSettings s;
    b.change(s);
    expect_invalid(s, b.key, b.rule);
  }
}

// The resolved form is checked by the same rules (the driver calls it for
// settings built or changed in code).
TEST(OptimizerSettings, TheResolvedFormHasTheSameRules) {
  OptimizerSettingsOf<Resolved> r;
  static_cast<OptimizerFixedSettings&>(r) = OptimizerFixedSettings{};
  r.runs = 1;
  r.patience = 300;
  r.local_evaluations = 100;
  r.anneal_violation_target = 1e-3;
  r.screen_moves = 1;
  r.candidates = 2;
  r.chains = 1;
  r.local_solver = LocalSolver::nlopt;
  r.stall_window = 100;
  r.stall_tolerance = 1e-3;
  r.refine_evaluations = 0;
  r.refine_work = 1e6;
  r.swap_tries = 0;
  r.swap_doubles = 0;
  r.reject_early = 0;
  EXPECT_NO_THROW(validate(r));
  auto bad = r;
  bad.local_evaluations = 5;
  expect_invalid(bad, "optimizer.local_evaluations", "at least 10");
  bad = r;
  bad.refine_circles = 0;
  expect_invalid(bad, "optimizer.refine_circles", "[1, 16]");
  bad = r;
  bad.stall_tolerance = -1;  // no "auto" sentinel any more: -1 is simply out of range
  expect_invalid(bad, "optimizer.stall_tolerance", "[0, 1)");
}

// A rule the reader does not check itself (the form is fine: a number) is
// validate()'s, reported at the key's line of the file.
TEST(OptimizerSettings, TheReaderReportsASettingsRuleAtItsLine) {
  const std::string yaml =
      "domains: [{face: f, z: 0, side: above, outline: {shape: circle, radius: 1}}]\n"
      "components:\n"
      "  - {name: A, shape: box, size: [0.1, 0.1, 0.1], mass: 1, face: f}\n"
      "objective: moments\n"
      "optimizer:\n"
      "  seed: 3\n"
      "  polish_overlap: 2\n";
  try {
    read_layout_file(load_spec_text(yaml, "s.yaml"));
    ADD_FAILURE() << "polish_overlap 2 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 7) << e.what();
    EXPECT_EQ(e.where().key, "optimizer.polish_overlap") << e.what();
    EXPECT_NE(e.rule().find("(0, 1]"), std::string::npos) << e.what();
  }
}

TEST(OptimizerSettings, LocalSolverNamesAreOneTable) {
  for (const auto& [solver, name] : kLocalSolverNames.names) {
    EXPECT_EQ(enum_name(solver), name);
    EXPECT_EQ(find_enum<LocalSolver>(name), solver);
  }
  EXPECT_FALSE(find_enum<LocalSolver>("auto"));  // a word of the files, no solver
  EXPECT_FALSE(find_enum<LocalSolver>("bfgs"));
}

// Every broken rule at once, one issue each (core/validation's Violations).
TEST(OptimizerSettings, EveryBrokenRuleIsReportedAtOnce) {
  OptimizerSettings s;
  s.runs = 0;
  s.polish_overlap = 2;
  s.refine_circles = 0;
  try {
    validate(s);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 3u) << e.what();
    EXPECT_EQ(e.issues()[0].where.key, "optimizer.runs");
    EXPECT_EQ(e.issues()[1].where.key, "optimizer.polish_overlap");
    EXPECT_EQ(e.issues()[2].where.key, "optimizer.refine_circles");
  }
}
