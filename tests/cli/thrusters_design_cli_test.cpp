// End-to-end: `satlayout thrusters optimize | study | compare`, small budgets.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <regex>
#include <sstream>

#include "../support/fired_demands.hpp"
#include "../support/run_command.hpp"
#include "../support/svg_reading.hpp"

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

bool is_number(const std::string& t, double& v) {
  std::istringstream in(t);
  return static_cast<bool>(in >> v) && in.eof();
}

// One axis of a chart (report/chart_svg): the tick labels' numbers against
// their pixel positions, so a drawn point can be read back as a value.
struct ChartAxis {
  std::vector<std::pair<double, double>> ticks;  // (px, value)
  double value(double px) const {
    const auto& [p0, v0] = ticks.front();
    const auto& [p1, v1] = ticks.back();
    return v0 + (px - p0) * (v1 - v0) / (p1 - p0);
  }
  double per_px() const { return std::abs((ticks.back().second - ticks.front().second) / (ticks.back().first - ticks.front().first)); }
};

// The y axis: labels right-aligned left of the plot, 4 px below their tick;
// the x axis: centred numeric labels under it.
ChartAxis chart_axis(const std::string& svg, bool y) {
  ChartAxis axis;
  const std::regex re(R"re(<text x="([^"]*)" y="([^"]*)"[^>]*text-anchor="([a-z]*)"[^>]*>([^<]*)</text>)re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it) {
    double v = 0;
    if ((*it)[3] != (y ? "end" : "middle") || !is_number((*it)[4], v)) continue;
    axis.ticks.emplace_back(y ? std::stod((*it)[2]) - 4 : std::stod((*it)[1]), v);
  }
  return axis;
}

// The (x, y) values of series k of a line chart, read back through its axes.
std::vector<std::pair<double, double>> series_values(const std::string& svg, std::size_t k) {
  const ChartAxis x = chart_axis(svg, false), y = chart_axis(svg, true);
  const std::string g = svg_group(svg, "series-" + std::to_string(k));
  std::vector<double> px;
  const auto lines = svg_elements(g, "polyline");
  if (!lines.empty()) {
    px = svg_numbers(lines.front(), "points");
  } else {
    for (const auto& c : svg_elements(g, "circle")) {
      px.push_back(svg_attr(c, "cx"));
      px.push_back(svg_attr(c, "cy"));
    }
  }
  std::vector<std::pair<double, double>> out;
  for (std::size_t i = 0; i + 1 < px.size(); i += 2) out.emplace_back(x.value(px[i]), y.value(px[i + 1]));
  return out;
}

// The legend's names of a line chart, in series order (left-aligned texts
// right of the plot).
std::vector<std::string> legend_names(const std::string& svg) {
  std::vector<std::string> names;
  const std::regex re(R"re(<text x="([^"]*)"[^>]*text-anchor="start"[^>]*>([^<]*)</text>)re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it)
    names.push_back((*it)[2]);
  return names;
}

// Series k of a study chart holds, at each count, the value `key` of the
// cell of `algorithm` in `cells` (study.json or timing.json).
void expect_series(const std::string& svg, std::size_t k, const nlohmann::json& cells, const std::string& algorithm,
                   const std::string& key) {
  const double tolerance = 0.02 * chart_axis(svg, true).per_px();  // a few rounded coordinates
  const auto points = series_values(svg, k);
  EXPECT_EQ(points.size(), 2u) << algorithm << " " << key;  // counts 4 and 6
  std::size_t matched = 0;
  for (const auto& c : cells) {
    if (c["algorithm"] != algorithm) continue;
    for (const auto& [count, value] : points)
      if (std::abs(count - c["count"].get<double>()) < 1e-6) {
        EXPECT_NEAR(value, c[key].get<double>(), tolerance) << algorithm << " " << key << " at " << c["count"];
        ++matched;
      }
  }
  EXPECT_EQ(matched, points.size()) << algorithm << " " << key << ": a point at no count of the study";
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

TEST(ThrustersDesignCli, StudyWritesItsCellsAndFigures3And4DrawThem) {
  const auto out = temp_dir("thr-study") / "s";
  fs::remove_all(out);
  const auto r = run_satlayout("thrusters study " + example("study-t.yaml") +
                               " --counts 4,6 --algorithms de,ga --runs 2 --population 10 --generations 4 --threads 2 "
                               "--quiet --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(read_text(out / "study.json"));
  ASSERT_EQ(j["cells"].size(), 4u);
  for (const auto& c : j["cells"]) {
    ASSERT_EQ(c["runs"].size(), 2u);
    // A cell's best, median and worst are those of its runs' fitness.
    const double f0 = c["runs"][0]["fitness"], f1 = c["runs"][1]["fitness"];
    EXPECT_EQ(c["best"].get<double>(), std::min(f0, f1));
    EXPECT_EQ(c["worst"].get<double>(), std::max(f0, f1));
    EXPECT_NEAR(c["median"].get<double>(), 0.5 * (f0 + f1), 1e-12 * std::abs(f0 + f1));
  }
  // Fig. 4: per algorithm the best, then the median, of each count's runs.
  const std::string fig4 = read_text(out / "fig4-fitness.svg");
  EXPECT_NE(fig4.find("Study T Fig. 4"), std::string::npos);
  EXPECT_EQ(legend_names(fig4), (std::vector<std::string>{"de best", "ga best", "de median", "ga median"}));
  expect_series(fig4, 0, j["cells"], "de", "best");
  expect_series(fig4, 1, j["cells"], "ga", "best");
  expect_series(fig4, 2, j["cells"], "de", "median");
  expect_series(fig4, 3, j["cells"], "ga", "median");
  // Fig. 3: each cell's median processor time of one run, as timing.json holds it.
  const auto timing = nlohmann::json::parse(read_text(out / "timing.json"));
  const std::string fig3 = read_text(out / "fig3-time.svg");
  EXPECT_NE(fig3.find("Study T Fig. 3"), std::string::npos);
  EXPECT_EQ(legend_names(fig3), (std::vector<std::string>{"de", "ga"}));
  expect_series(fig3, 0, timing["cells"], "de", "cpu_seconds_median");
  expect_series(fig3, 1, timing["cells"], "ga", "cpu_seconds_median");
}

// `thrusters compare` of reference-6 against the same six thrusters on a
// cube twice as large, each position doubled: every torque arm doubles, so
// a demand the reference attains without saturating takes half the thrust
// and half the on-time from every thruster. The expected on-times follow
// from reference-6's geometry (examples/thrusters/reference-6.yaml, F = 10 N,
// t_s = 0.2 s, t = f / F * t_s) on study-t.yaml's 14 demands of 5 N*m (the
// six axes and the eight diagonals, 5/sqrt(3) N*m a component):
//  - T5 and T6 alone give +-Y torque with a 1 m arm: T5 fires f = 5 N for +Y
//    and 5/sqrt(3) N for each of the 4 diagonals with +Y: t5 = 0.1 + 0.4/sqrt(3) s;
//    T6 the same for -Y.
//  - T1..T4 give (x, z) torques (-1, -1), (1, 1), (-1, 1), (1, -1) N*m per N:
//    an axis demand takes 2.5 N from each of the two thrusters around it (T2
//    and T4 for +X, T1 and T3 for -X, T2 and T3 for +Z, T1 and T4 for -Z), a
//    diagonal 5/sqrt(3) N from the one thruster along its (x, z) part (twice:
//    +-Y). So each of T1..T4: two axis demands and two diagonals,
//    t = 2 * 0.05 + 2 * 0.2/sqrt(3) / 2 = 0.1 + 0.2/sqrt(3) s.
//  - Total 0.6 + 1.6/sqrt(3) s; no demand saturates (the largest thrust is 5 N < 10 N).
TEST(ThrustersDesignCli, CompareHalvesEveryOnTimeWhenTheArmsDouble) {
  const auto doubled = write_temp_file("reference-6-doubled-arms.yaml", R"(name: reference-6-doubled-arms
body: {size: [4 m, 4 m, 4 m], frame_origin: body_centre}
com: [0, 0, 0]
thruster_defaults: {max_thrust: 10 N, mass_flow: 3.5 g/s, min_on_time: 3 ms}
thrusters:
  - {name: T1, position: [-2, -2, 2], direction: [0, 1, 0]}
  - {name: T2, position: [2, -2, -2], direction: [0, 1, 0]}
  - {name: T3, position: [2, -2, 2], direction: [0, 1, 0]}
  - {name: T4, position: [-2, -2, -2], direction: [0, 1, 0]}
  - {name: T5, position: [0, 0, 2], direction: [1, 0, 0]}
  - {name: T6, position: [0, 0, -2], direction: [1, 0, 0]}
)");
  const auto cmp = temp_dir("thr-compare") / "c";
  fs::remove_all(cmp);
  const auto c = run_satlayout("thrusters compare " + example("reference-6.yaml") + " '" + doubled.string() +
                               "' --demands " + example("study-t.yaml") + " --out '" + cmp.string() + "'");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const auto k = nlohmann::json::parse(read_text(cmp / "compare.json"));
  ASSERT_EQ(k["demands"].size(), 14u);
  ASSERT_EQ(k["configurations"].size(), 2u);
  const double r3 = std::sqrt(3.0);
  const std::vector<double> reference{0.1 + 0.2 / r3, 0.1 + 0.2 / r3, 0.1 + 0.2 / r3, 0.1 + 0.2 / r3,
                                      0.1 + 0.4 / r3, 0.1 + 0.4 / r3};
  const double total = 0.6 + 1.6 / r3;
  for (int n = 0; n < 2; ++n) {
    const auto& cfg = k["configurations"][n];
    const double scale = n == 0 ? 1.0 : 0.5;
    ASSERT_EQ(cfg["fired_on_time"].size(), 6u);
    for (std::size_t i = 0; i < 6; ++i) {
      EXPECT_NEAR(cfg["fired_on_time"][i].get<double>(), scale * reference[i], 1e-12) << cfg["label"] << " T" << i + 1;
      // Every command is above t_min = 3 ms: fired as commanded.
      EXPECT_EQ(cfg["commanded_on_time"][i], cfg["fired_on_time"][i]) << cfg["label"] << " T" << i + 1;
    }
    EXPECT_NEAR(cfg["total_on_time"].get<double>(), scale * total, 1e-12);
    EXPECT_NEAR(cfg["fuel"].get<double>(), 3.5e-3 * scale * total, 1e-14);  // mass flow times on-time
    EXPECT_NEAR(cfg["fired_error"].get<double>(), 0, 1e-12);  // every demand attained after firing
    EXPECT_NEAR(cfg["commanded_error"].get<double>(), 0, 1e-12);
  }
  EXPECT_EQ(k["configurations"][1]["label"], "reference-6-doubled-arms");
  EXPECT_NEAR(k["on_time_saving_second_vs_first"].get<double>(), 0.5, 1e-12);
  EXPECT_NE(c.out.find(fmt::format("total on-time {:.6g} s", total)), std::string::npos) << c.out;

  // Fig. 5: bar i of configuration n reaches configuration n's on-time of thruster i.
  const std::string fig5 = read_text(cmp / "fig5-on-time.svg");
  const ChartAxis y = chart_axis(fig5, true);
  for (int n = 0; n < 2; ++n)
    for (std::size_t i = 0; i < 6; ++i) {
      const auto bar = svg_elements(svg_group(fig5, fmt::format("bar-{}-{}", n, i)), "rect");
      ASSERT_EQ(bar.size(), 1u) << n << " " << i;
      EXPECT_NEAR(y.value(svg_attr(bar[0], "y")), (n == 0 ? 1.0 : 0.5) * reference[i], 0.02 * y.per_px()) << n << " " << i;
    }
  EXPECT_NE(fig5.find(fmt::format("reference-6-doubled-arms ({:.3f} s)", 0.5 * total)), std::string::npos);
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
