// The design loop: when no detail-layout run is exactly feasible, γ of the
// floors whose units broke a constraint drops by gamma_step, never below γ0,
// at most `retries` times; the loop stops early once every failing floor is
// at γ0. A zero annealing budget makes the detail layout fail on purpose.
#include "satlayout/bus/bus_spec_reader.hpp"
#include "satlayout/optimize/bus_design.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace satlayout;
using namespace satlayout::bus;

namespace {

BusSpec edited_example(const std::vector<std::pair<std::string, std::string>>& edits) {
  std::ifstream in(std::string(SATLAYOUT_SOURCE_DIR) + "/examples/layout/geo-comsat.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string t = ss.str();
  for (const auto& [from, to] : edits) {
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) t.replace(at, from.size(), to);
  }
  return read_bus_spec(load_spec_text(t, "geo-comsat.yaml"));
}

}  // namespace

TEST(BusDesign, FailedFloorsAreTightenedAtMostRetriesTimes) {
  const BusSpec spec = edited_example({{"iterations: 1000", "iterations: 0"}, {"retries: 4", "retries: 10"}});
  BusDesignOptions opt;
  opt.seed = 1;
  const BusDesign d = design_bus(spec, opt);
  ASSERT_FALSE(d.feasible);
  const double g0 = spec.primary.gamma0, step = spec.primary.gamma_step;
  // γ starts at γ0 + 0.2 on every floor; with step 0.05 at most 4 drops reach γ0.
  ASSERT_GE(d.attempts.size(), 2u);
  EXPECT_LE(d.attempts.size(), 5u);
  for (double g : d.attempts.front().gamma) EXPECT_NEAR(g, g0 + 0.2, 1e-12);
  for (std::size_t a = 0; a + 1 < d.attempts.size(); ++a) {
    const auto& now = d.attempts[a];
    const auto& next = d.attempts[a + 1];
    EXPECT_EQ(now.feasible_runs, 0);
    EXPECT_FALSE(now.tightened.empty());
    for (std::size_t j = 0; j < now.gamma.size(); ++j) {
      const bool tightened = std::count(now.tightened.begin(), now.tightened.end(), static_cast<int>(j + 1)) > 0;
      EXPECT_NEAR(next.gamma[j], tightened ? std::max(g0, now.gamma[j] - step) : now.gamma[j], 1e-12);
      EXPECT_GE(next.gamma[j], g0 - 1e-12);
    }
  }
  // Each attempt's assignment honours its own γ.
  for (const auto& a : d.attempts) {
    const auto p = assignment_problem(spec, d.config, a.gamma);
    EXPECT_TRUE(p.feasible(a.assignment.floor_of));
  }
}

TEST(BusDesign, RetriesBoundTheAttempts) {
  const BusSpec spec = edited_example({{"iterations: 1000", "iterations: 0"}, {"retries: 4", "retries: 1"}});
  const BusDesign d = design_bus(spec, BusDesignOptions{});
  EXPECT_EQ(d.attempts.size(), 2u);
  EXPECT_TRUE(d.attempts.back().tightened.empty());  // the last attempt tightens nothing
}

TEST(BusDesign, AStopKeepsTheFinishedRunsOfTheAttemptAndMakesNoOtherAttempt) {
  const BusSpec spec = edited_example({{"iterations: 1000", "iterations: 20"}});
  BusDesignOptions opt;
  opt.runs = 3;
  int run_seen = -1;
  opt.progress = [&](int, int run, int, double) { run_seen = run; };
  opt.stop = [&] { return run_seen >= 1; };  // during the second run
  const BusDesign d = design_bus(spec, opt);
  EXPECT_TRUE(d.interrupted);
  EXPECT_EQ(d.runs_requested, 3);
  ASSERT_EQ(d.runs.size(), 1u);
  EXPECT_EQ(d.runs[0].seed, opt.seed);
  EXPECT_EQ(d.attempts.size(), 1u);
  EXPECT_EQ(d.stop_reason, "interrupted");
  EXPECT_EQ(d.statistics.runs, 1);
  EXPECT_EQ(d.best().seed, opt.seed);
}
