// Reading layout input files: the example, defaults, and the errors
// (file:line:col, key, value, rule) for unknown keys and bad values.
#include <gtest/gtest.h>

#include "satlayout/core/error.hpp"
#include "satlayout/io/spec_node.hpp"
#include "satlayout/optimize/layout_algorithm_settings.hpp"
#include "satlayout/report/layout_result_json.hpp"
#include "satlayout/layout/layout_spec_reader.hpp"

#include <cmath>

using namespace satlayout;
using namespace satlayout::layout;

namespace {

const char* kBase = R"(
domains:
  - {face: deck, z: 0.9, side: above, outline: {shape: rectangle, size: [1.7 m, 1400 mm]},
     keep_outs: [{shape: circle, radius: 300 mm}]}
components:
  - {name: A, shape: box, size: [200 mm, 100 mm, 50 mm], mass: 3 kg, face: deck, rotation: steps90, rotation_deg: 90}
  - {name: B, shape: cylinder, radius: 0.1, height: 0.2, mass: 2, face: deck, fixed: true, position: [0.5, 0.3]}
constraints:
  com: {expected: [0, 0], tolerance: [3 mm, 3 mm]}
  near: [{a: A, b: B, distance: 400 mm}]
  near_wall: [{part: A, wall: +y, distance: 150 mm}]
  stability: {region: B, include: [g7, g11]}
objective: {products: 1, moments: 0.01}
)";

std::string error_of(const std::string& yaml) {
  try {
    read_layout_spec(load_spec_text(yaml, "bad.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST(LayoutSpecReader, ReadsUnitsModesAndDefaults) {
  const LayoutSpec s = read_layout_spec(load_spec_text(kBase, "base.yaml"));
  ASSERT_EQ(s.domains.size(), 1u);
  EXPECT_DOUBLE_EQ(std::get<Rect>(s.domains[0].outline).half_size.y(), 0.7);
  EXPECT_EQ(s.domains[0].keep_outs.size(), 1u);
  EXPECT_DOUBLE_EQ(s.components[0].size.x(), 0.2);
  EXPECT_EQ(s.components[0].rotation, RotationMode::steps90);
  EXPECT_NEAR(s.components[0].angle_rad, M_PI / 2, 1e-15);
  EXPECT_TRUE(s.components[1].position_fixed);
  EXPECT_NEAR(component_z(s, 1), 1.0, 1e-15);  // stands on the deck at 0.9 m, h/2 = 0.1 m
  EXPECT_DOUBLE_EQ(s.com.tolerance.x(), 0.003);
  EXPECT_DOUBLE_EQ(s.near[0].distance, 0.4);
  EXPECT_EQ(s.near_wall[0].wall, Wall::plus_y);
  EXPECT_EQ(s.stability.region, StabilityRegion::b);
  EXPECT_TRUE(s.stability.include[0]);
  EXPECT_FALSE(s.stability.include[1]);
  EXPECT_TRUE(s.stability.include[4]);
  EXPECT_DOUBLE_EQ(s.objective.w_moments, 0.01);
  EXPECT_DOUBLE_EQ(s.tolerance, 1e-6);
  EXPECT_DOUBLE_EQ(s.circle_accuracy, 0.005);
  const LayoutFile file = read_layout_file(load_spec_text(kBase, "base.yaml"));
  EXPECT_FALSE(file.settings.runs);  // auto
  EXPECT_FALSE(file.settings.candidates);
  EXPECT_FALSE(file.settings.local_solver);
  EXPECT_EQ(read_layout_file(load_spec_text(std::string(kBase) + "optimizer: {local_solver: lbfgspp}\n", "b.yaml"))
                .settings.local_solver,
            LocalSolver::lbfgspp);
  // The optimizer block's problem entries go to the problem.
  const LayoutFile accuracies = read_layout_file(
      load_spec_text(std::string(kBase) + "optimizer: {circle_accuracy: 2 mm, tolerance: 3 um, seed: 9}\n", "c.yaml"));
  EXPECT_DOUBLE_EQ(accuracies.spec.circle_accuracy, 0.002);
  EXPECT_DOUBLE_EQ(accuracies.spec.tolerance, 3e-6);
  EXPECT_EQ(accuracies.settings.seed, 9u);
}

TEST(LayoutSpecReader, SearchSettingsAreAutoUnlessSet) {
  const auto read = [](const std::string& optimizer) {
    return read_layout_file(load_spec_text(std::string(kBase) + optimizer, "b.yaml")).settings;
  };
  const auto defaults = read("");
  EXPECT_FALSE(defaults.local_evaluations);  // auto
  EXPECT_FALSE(defaults.screen_moves);
  EXPECT_FALSE(defaults.runs);
  EXPECT_FALSE(defaults.candidates);
  EXPECT_FALSE(defaults.chains);
  const auto set = read("optimizer: {local_evaluations: 250, screen_moves: 3, runs: 3, candidates: 2, chains: 4}\n");
  EXPECT_EQ(set.local_evaluations, 250);
  EXPECT_EQ(set.screen_moves, 3);
  EXPECT_EQ(set.runs, 3);
  EXPECT_EQ(set.candidates, 2);
  EXPECT_EQ(set.chains, 4);
  const auto written = read(
      "optimizer: {local_evaluations: auto, screen_moves: auto, local_solver: auto, runs: auto, candidates: auto, "
      "chains: auto}\n");
  EXPECT_FALSE(written.local_evaluations);
  EXPECT_FALSE(written.screen_moves);
  EXPECT_FALSE(written.local_solver);
  EXPECT_FALSE(written.runs);
  EXPECT_FALSE(written.candidates);
  EXPECT_FALSE(written.chains);
  EXPECT_FALSE(defaults.stall_window);  // auto
  EXPECT_FALSE(defaults.patience);  // auto
  EXPECT_FALSE(read("optimizer: {patience: auto}\n").patience);
  EXPECT_EQ(read("optimizer: {patience: 40}\n").patience, 40);
  EXPECT_FALSE(read("optimizer: {stall_window: auto}\n").stall_window);
  EXPECT_EQ(read("optimizer: {stall_window: 0}\n").stall_window, 0);
  EXPECT_EQ(read("optimizer: {local_solver: nlopt}\n").local_solver, LocalSolver::nlopt);
  EXPECT_FALSE(defaults.refine_evaluations);  // auto
  EXPECT_FALSE(read("optimizer: {refine_evaluations: auto}\n").refine_evaluations);
  const auto refine = read("optimizer: {refine_evaluations: 0, refine_cooling: 0.5, refine_work: 3e6}\n");
  EXPECT_EQ(refine.refine_evaluations, 0);
  EXPECT_EQ(refine.refine_cooling, 0.5);
  EXPECT_EQ(refine.refine_work, 3e6);
  EXPECT_FALSE(defaults.refine_work);  // auto
  EXPECT_FALSE(read("optimizer: {refine_work: auto}\n").refine_work);
  EXPECT_FALSE(defaults.swap_tries);  // auto
  EXPECT_FALSE(read("optimizer: {swap_tries: auto}\n").swap_tries);
  const auto swaps = read("optimizer: {swap_tries: 0, swap_similar_area: 0.3, swap_doubles: 0.5}\n");
  EXPECT_EQ(swaps.swap_tries, 0);
  EXPECT_EQ(swaps.swap_similar_area, 0.3);
  EXPECT_EQ(swaps.swap_doubles, 0.5);
  EXPECT_FALSE(defaults.swap_doubles);  // auto
  EXPECT_FALSE(read("optimizer: {swap_doubles: auto}\n").swap_doubles);
  EXPECT_EQ(read("optimizer: {swap_doubles: 0}\n").swap_doubles, 0);
  EXPECT_FALSE(defaults.reject_early);  // auto
  EXPECT_FALSE(read("optimizer: {reject_early: auto}\n").reject_early);
  EXPECT_EQ(read("optimizer: {reject_early: 2.5}\n").reject_early, 2.5);
  EXPECT_EQ(read("optimizer: {reject_early: 0}\n").reject_early, 0);
  EXPECT_FALSE(defaults.stall_tolerance);  // auto
  EXPECT_FALSE(read("optimizer: {stall_tolerance: auto}\n").stall_tolerance);
  EXPECT_EQ(read("optimizer: {stall_tolerance: 0.01}\n").stall_tolerance, 0.01);
  EXPECT_FALSE(defaults.anneal_violation_target);  // auto
  EXPECT_FALSE(read("optimizer: {anneal_violation_target: auto}\n").anneal_violation_target);
  EXPECT_EQ(read("optimizer: {anneal_violation_target: 0.002}\n").anneal_violation_target, 0.002);
  const std::pair<const char*, const char*> bad_cases[] = {
      {"optimizer: {screen_moves: 0}\n", "screen_moves"},
      {"optimizer: {screen_moves: many}\n", "screen_moves"},
      {"optimizer: {local_evaluations: 5}\n", "local_evaluations"},
      {"optimizer: {refine_evaluations: -1}\n", "refine_evaluations"},
      {"optimizer: {refine_evaluations: lots}\n", "refine_evaluations"},
      {"optimizer: {refine_cooling: 0}\n", "refine_cooling"},
      {"optimizer: {refine_work: 0}\n", "refine_work"},
      {"optimizer: {refine_work: -1}\n", "refine_work"},
      {"optimizer: {swap_tries: -1}\n", "swap_tries"},
      {"optimizer: {swap_tries: few}\n", "swap_tries"},
      {"optimizer: {swap_similar_area: 1}\n", "swap_similar_area"},
      {"optimizer: {swap_doubles: -1}\n", "swap_doubles"},
      {"optimizer: {swap_doubles: twice}\n", "swap_doubles"},
      {"optimizer: {reject_early: -1}\n", "reject_early"},
      {"optimizer: {reject_early: often}\n", "reject_early"},
      {"optimizer: {stall_tolerance: -1}\n", "stall_tolerance"},
      {"optimizer: {stall_tolerance: 1}\n", "stall_tolerance"},
      {"optimizer: {stall_tolerance: little}\n", "stall_tolerance"},
      {"optimizer: {anneal_violation_target: 0}\n", "anneal_violation_target"},
      {"optimizer: {anneal_violation_target: -1}\n", "anneal_violation_target"},
      {"optimizer: {anneal_violation_target: loose}\n", "anneal_violation_target"}};
  for (const auto& [bad, key] : bad_cases) {
    std::string msg;
    try {
      read(bad);
    } catch (const InputError& e) {
      msg = e.what();
    }
    EXPECT_NE(msg.find("b.yaml:"), std::string::npos) << bad << msg;
    EXPECT_NE(msg.find(key), std::string::npos) << msg;
  }
}

TEST(LayoutSpecReader, BadInputNamesKeyValueAndRule) {
  const std::string base = kBase;
  struct Case {
    std::string from, to, expect;
  } cases[] = {
      {"objective: {products: 1, moments: 0.01}", "objective: {products: 1, moment: 0.01}", "moment"},
      {"side: above", "side: up", "must be one of: above, below"},
      {"mass: 3 kg", "mass: -3 kg", "must be positive"},
      {"mass: 3 kg", "mass: 3 m", "components[0].mass"},
      {"face: deck, rotation", "face: roof, rotation", "no domain has this face name"},
      {"{a: A, b: B, distance: 400 mm}", "{a: A, b: Z, distance: 400 mm}", "no component has this name"},
      {"wall: +y", "wall: outline", "its walls are +x, -x, +y, -y"},
      {"include: [g7, g11]", "include: [g7, g12]", "g12"},
      {"fixed: true, position: [0.5, 0.3]", "fixed: true", "a fixed component needs a position"},
      {"size: [200 mm, 100 mm, 50 mm]", "size: [200 mm, 0, 50 mm]", "every side must be positive"},
      {"rotation: steps90", "rotation: sometimes", "must be one of: fixed, free, steps90"},
  };
  for (const auto& c : cases) {
    const std::string msg = error_of(replaced(base, c.from, c.to));
    EXPECT_NE(msg.find("bad.yaml:"), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.expect), std::string::npos) << c.to << " -> " << msg;
  }
  EXPECT_NE(error_of(base + "optimizer: {runs: 0}\n").find("optimizer.runs"), std::string::npos);
  for (const char* bad : {"runs: 10001", "runs: many", "candidates: 0", "candidates: 65", "candidates: -1", "chains: 0",
                          "chains: 65", "chains: two"}) {
    const std::string msg = error_of(base + "optimizer: {" + bad + "}\n");
    const std::string key = std::string(bad).substr(0, std::string(bad).find(':'));
    EXPECT_NE(msg.find("optimizer." + key), std::string::npos) << msg;
    EXPECT_NE(msg.find("or be auto"), std::string::npos) << msg;
  }
  EXPECT_NE(error_of(base + "optimizer: {penalty_growth: 1}\n").find("greater than 1"), std::string::npos);
  EXPECT_NE(error_of(base + "extra: 1\n").find("extra"), std::string::npos);
  const std::string solver = error_of(base + "optimizer: {local_solver: bfgs}\n");
  EXPECT_NE(solver.find("local_solver"), std::string::npos) << solver;
  EXPECT_NE(solver.find("must be one of: auto, nlopt, lbfgspp"), std::string::npos) << solver;
}

TEST(LayoutSpecReader, ResultJsonReadsBackToTheSameProblem) {
  const LayoutSpec s = read_layout_spec(load_spec_text(kBase, "base.yaml"));
  Pose q = spec_pose(s);
  q[0] = -0.4;
  q[1] = 0.55;
  const LayoutAlgorithmSettings settings = resolve(OptimizerSettings{}, LayoutProblem(s));
  const auto j = layout_spec_json(s, settings, q);
  const LayoutFile file = read_layout_file(load_spec_text(j.dump(2), "result.json"), SpecForm::result);
  const LayoutSpec& back = file.spec;
  // The settings the runs used read back as given ones, the same again when resolved.
  EXPECT_EQ(file.settings.runs, settings.runs);
  EXPECT_EQ(file.settings.local_solver, settings.local_solver);
  EXPECT_EQ(file.settings.stall_tolerance, settings.stall_tolerance);
  EXPECT_EQ(optimizer_json(back, resolve(file.settings, LayoutProblem(back))), j["optimizer"]);
  EXPECT_EQ(back.tolerance, s.tolerance);
  EXPECT_EQ(back.circle_accuracy, s.circle_accuracy);
  const Pose qb = spec_pose(back);
  ASSERT_EQ(qb.size(), q.size());
  for (std::size_t k = 0; k < q.size(); ++k) EXPECT_NEAR(qb[k], q[k], 1e-15) << k;
  EXPECT_EQ(back.components[0].rotation, RotationMode::steps90);
  EXPECT_EQ(back.near_wall[0].wall, Wall::plus_y);
  EXPECT_EQ(back.stability.include, s.stability.include);
  EXPECT_DOUBLE_EQ(back.com.tolerance.y(), 0.003);
  EXPECT_DOUBLE_EQ(back.objective.w_moments, 0.01);
  // A component whose z disagrees with its face is refused.
  auto bad = j;
  bad["components"][0]["position"][2] = 5.0;
  EXPECT_THROW(read_layout_spec(load_spec_text(bad.dump(), "result.json"), SpecForm::result), InputError);
}

TEST(LayoutSpecReader, EveryExampleReads) {
  for (const char* name : {"teng-2010", "teng-2010-r600", "small-deck", "study-l-floors"}) {
    const LayoutSpec s =
        read_layout_spec_file(std::string(SATLAYOUT_SOURCE_DIR) + "/examples/layout/" + name + ".yaml");
    EXPECT_FALSE(s.components.empty()) << name;
  }
  const LayoutSpec teng = read_layout_spec_file(std::string(SATLAYOUT_SOURCE_DIR) + "/examples/layout/teng-2010.yaml");
  ASSERT_EQ(teng.components.size(), 18u);
  EXPECT_NEAR(teng.components[0].radius, (std::sqrt(2.0) - 1) * 0.5, 1e-15);
  EXPECT_NEAR(teng.components[4].mass, std::pow((3 - 2 * std::sqrt(2.0)) * 500, 2) / 1000, 1e-12);
  EXPECT_EQ(teng.domains[1].normal_sign, -1);
}
