// End-to-end: `satlayout thrusters optimize | study | compare`, small budgets.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

#include "../support/fired_demands.hpp"
#include "../support/run_command.hpp"

using namespace satlayout::testing;
namespace fs = std::filesystem;

namespace {
std::string example(const std::string& f) { return "'" + source_path("examples/thrusters/" + f) + "'"; }

std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}
}  // namespace

TEST(ThrustersDesignCli, OptimizeIsByteIdenticalForOneAndTwoThreads) {
  const auto base = temp_dir("thr-design");
  const fs::path d1 = base / "t1", d2 = base / "t2";
  fs::remove_all(d1);
  fs::remove_all(d2);
  for (const auto& [dir, threads] : {std::pair{d1, 1}, std::pair{d2, 2}}) {
    const auto r = run_satlayout("thrusters optimize " + example("study-t.yaml") +
                                 " --algorithm pso --generations 10 --population 12 --seed 5 --polish --quiet --threads " +
                                 std::to_string(threads) + " --out '" + dir.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const auto names = files_in(d1);
  EXPECT_EQ(names, files_in(d2));
  for (const char* f : {"best.yaml", "result.json", "convergence.svg", "config.svg", "timing.json", "compare.json",
                        "fig5-on-time.svg"})
    EXPECT_TRUE(std::find(names.begin(), names.end(), f) != names.end()) << f;
  for (const auto& n : names) {
    if (n == "timing.json") continue;
    EXPECT_EQ(read_text(d1 / n), read_text(d2 / n)) << n;
  }
  const auto j = nlohmann::json::parse(read_text(d1 / "result.json"));
  EXPECT_TRUE(j["best"]["feasible"].get<bool>());
  EXPECT_TRUE(j["recheck_from_file"]["feasible"].get<bool>());
  // The reader normalises directions again: equal up to round-off.
  EXPECT_NEAR(j["recheck_from_file"]["objective_value"][0].get<double>(), j["best"]["objective_value"][0].get<double>(),
              1e-9 * j["best"]["objective_value"][0].get<double>());
  EXPECT_LE(j["best"]["objective_value"][0].get<double>(), j["reference"]["objective_value"][0].get<double>());
  EXPECT_EQ(j["history"]["best"].size(), 11u);
  EXPECT_FALSE(read_text(d1 / "result.json").find("seconds") != std::string::npos);  // timings only in timing.json

  // The written configuration is a thruster file analyze and allocate accept.
  const auto a = run_satlayout("thrusters analyze '" + (d1 / "best.yaml").string() + "'");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_TRUE(nlohmann::json::parse(a.out)["positive_spanning"].get<bool>());
  const auto al = run_satlayout("thrusters allocate '" + (d1 / "best.yaml").string() + "' --torque 5,0,0");
  ASSERT_EQ(al.exit_code, 0) << al.err;
}

TEST(ThrustersDesignCli, Geo12DesignIsSingleFailureTolerantAtBothComsFromTheWrittenFile) {
  const auto out = temp_dir("thr-geo12") / "g";
  const auto r = run_satlayout("thrusters optimize " + example("geo-12-design.yaml") +
                               " --generations 10 --quiet --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(read_text(out / "result.json"));
  EXPECT_TRUE(j["recheck_from_file"]["feasible"].get<bool>());
  for (const auto& c : j["best"]["constraints"]) EXPECT_TRUE(c["satisfied"].get<bool>()) << c["name"];
  const auto a = run_satlayout("thrusters analyze '" + (out / "best.yaml").string() + "'");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto k = nlohmann::json::parse(a.out);
  ASSERT_EQ(k["per_com"].size(), 2u);
  for (const auto& com : k["per_com"]) {
    EXPECT_TRUE(com["positive_spanning"].get<bool>());
    for (const auto& f : com["single_failure"]) EXPECT_TRUE(f["positive_spanning"].get<bool>()) << f["failed"];
  }
}

TEST(ThrustersDesignCli, ParetoWritesTheFrontWithTheReferenceMarked) {
  const std::string ref = source_path("examples/thrusters/reference-6.yaml");
  const auto design = write_temp_file("pareto.yaml", R"(name: pareto
body: {size: [2, 2, 2], frame_origin: body_centre}
com: [0, 0, 0]
thruster_defaults: {max_thrust: 10 N, mass_flow: 3.5 g/s, min_on_time: 3 ms}
design:
  thrusters: 6
  max_exhaust_angle: 90 deg
  symmetry: z
  initial: [")" + ref + R"("]
  reference: ")" + ref + R"("
  demands: {axes_and_diagonals: 5 N*m}
  objective: pareto
  optimizer: {population: 16, generations: 10, seed: 3}
)");
  const auto out = temp_dir("thr-pareto") / "p";
  const auto r = run_satlayout("thrusters optimize '" + design.string() + "' --threads 2 --quiet --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(read_text(out / "front.json"));
  ASSERT_FALSE(j["front"].empty());
  EXPECT_TRUE(j.contains("reference"));
  const std::string csv = read_text(out / "front.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), static_cast<long>(j["front"].size()) + 1);
  const std::string svg = read_text(out / "front.svg");
  EXPECT_NE(svg.find("reference configuration"), std::string::npos);
  const auto res = nlohmann::json::parse(read_text(out / "result.json"));
  EXPECT_EQ(res["algorithm"], "nsga2");
  // The written design is the feasible front point of least on-time.
  EXPECT_NEAR(res["best"]["terms"]["total_on_time"].get<double>(), j["front"][0]["total_on_time"].get<double>(), 1e-12);
}

TEST(ThrustersDesignCli, InfeasibleSpecExitsThreeNamingTheConstraint) {
  // Four thrusters all on +x firing along the normal cannot span the torque space.
  const auto design = write_temp_file("infeasible.yaml", R"(name: infeasible
body: {size: [2, 2, 2], frame_origin: body_centre}
com: [0, 0, 0]
thruster_defaults: {max_thrust: 10 N, mass_flow: 3.5 g/s, min_on_time: 3 ms}
design:
  thrusters: 4
  faces: "+x"
  max_exhaust_angle: 0 deg
  demands: {axes_and_diagonals: 5 N*m}
  objective: fuel
  optimizer: {algorithm: de, population: 10, generations: 5, seed: 1}
)");
  const auto out = temp_dir("thr-infeasible") / "o";
  const auto r = run_satlayout("thrusters optimize '" + design.string() + "' --quiet --out '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("infeasible"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("most violated: "), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(read_text(out / "result.json"));
  EXPECT_FALSE(j["best"]["feasible"].get<bool>());
  EXPECT_FALSE(j["best"]["most_violated"].is_null());
}

TEST(ThrustersDesignCli, BadInputExitsTwo) {
  const auto r = run_satlayout("thrusters optimize " + example("study-t.yaml") + " --algorithm nsga2 --quiet --out /tmp");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nsga2"), std::string::npos) << r.err;
  const auto bad = write_temp_file("bad-design.yaml", "name: x\nbody: {size: [2, 2, 2], frame_origin: body_centre}\n"
                                                      "com: [0, 0, 0]\nthruster_defaults: {max_thrust: 10 N, isp: 2845, "
                                                      "min_on_time: 3 ms}\ndesign: {thrusters: 4, demand: 1}\n");
  const auto b = run_satlayout("thrusters optimize '" + bad.string() + "' --quiet");
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_NE(b.err.find("demand"), std::string::npos) << b.err;
  const auto c = run_satlayout("thrusters study " + example("study-t.yaml") + " --counts 4,x --quiet");
  EXPECT_EQ(c.exit_code, 2);
}

TEST(ThrustersDesignCli, StudyAndCompare) {
  const auto out = temp_dir("thr-study") / "s";
  fs::remove_all(out);
  const auto r = run_satlayout("thrusters study " + example("study-t.yaml") +
                               " --counts 4,6 --algorithms de,ga --runs 2 --population 10 --generations 4 --threads 2 "
                               "--quiet --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(read_text(out / "study.json"));
  ASSERT_EQ(j["cells"].size(), 4u);
  for (const auto& c : j["cells"]) {
    EXPECT_LE(c["best"].get<double>(), c["median"].get<double>());
    EXPECT_LE(c["median"].get<double>(), c["worst"].get<double>());
    EXPECT_EQ(c["runs"].size(), 2u);
  }
  for (const char* f : {"study.md", "fig3-time.svg", "fig4-fitness.svg", "timing.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;

  const auto cmp = temp_dir("thr-compare") / "c";
  const auto c = run_satlayout("thrusters compare " + example("reference-6.yaml") + " " + example("reference-6.yaml") +
                               " --demands " + example("study-t.yaml") + " --out '" + cmp.string() + "'");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const auto k = nlohmann::json::parse(read_text(cmp / "compare.json"));
  ASSERT_EQ(k["configurations"].size(), 2u);
  EXPECT_EQ(k["configurations"][0]["fired_on_time"], k["configurations"][1]["fired_on_time"]);
  EXPECT_NEAR(k["on_time_saving_second_vs_first"].get<double>(), 0, 1e-15);
  EXPECT_NE(read_text(cmp / "fig5-on-time.svg").find("<svg"), std::string::npos);
}

namespace {
// Optimises `design` with `args` and checks the written best.yaml from
// outside: every demand of the file (axes_and_diagonals of `magnitude`) at
// every CoM through `thrusters allocate` with the file's allocation and
// minimum-on-time policy, fired error <= the tolerance.
void expect_written_design_meets_every_demand_after_firing(const std::string& design, const std::string& args,
                                                           double magnitude, int coms, const std::string& tag) {
  const auto out = temp_dir("thr-fired-" + tag) / "o";
  fs::remove_all(out);
  const auto r = run_satlayout("thrusters optimize " + example(design) + " " + args + " --quiet --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = read_text(source_path("examples/thrusters/" + design));
  const std::string method = design_choice(text, "allocation", "redistributed");
  const std::string policy = design_choice(text, "min_on_time", "drop");
  const double tolerance = 1e-6;  // the files' demand_tolerance (the default where not given)
  const auto j = nlohmann::json::parse(read_text(out / "result.json"));
  EXPECT_EQ(j["allocation"], method);
  EXPECT_EQ(j["min_on_time"], policy);
  EXPECT_EQ(j["demand_tolerance"].get<double>(), tolerance);
  const auto check = check_fired_demands(out / "best.yaml", axes_and_diagonals(magnitude), method, policy, coms, tolerance);
  EXPECT_EQ(check.calls, 14 * coms);
  EXPECT_EQ(check.missed, 0) << design << " " << args << ": worst " << check.worst << "\n" << check.failures;
  // The result says the same about its own demands: every one attained after firing.
  for (const auto& com : j["best"]["per_com"]) {
    EXPECT_EQ(com["demands_attained"].get<int>(), 14) << tag;
    for (const auto& d : com["demands"]) EXPECT_LE(d["fired_error"].get<double>(), tolerance) << tag << d.dump();
  }
}
}  // namespace

TEST(ThrustersDesignCli, StudyTDesignMeetsEveryDemandAfterFiringByAllocate) {
  // The shipped settings (DE 50 x 400 + polish, seed 1), another seed, and a small budget.
  expect_written_design_meets_every_demand_after_firing("study-t.yaml", "", 5, 1, "st1");
  expect_written_design_meets_every_demand_after_firing("study-t.yaml", "--seed 2", 5, 1, "st2");
  expect_written_design_meets_every_demand_after_firing("study-t.yaml", "--seed 3 --population 16 --generations 20", 5, 1,
                                                        "st3");
}

TEST(ThrustersDesignCli, Geo12DesignMeetsEveryDemandAfterFiringAtBothComsByAllocate) {
  expect_written_design_meets_every_demand_after_firing("geo-12-design.yaml", "--generations 10", 5, 2, "g12");
}
