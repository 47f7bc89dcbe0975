// End-to-end: `satlayout thrusters analyze|allocate` on the example files.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>

#include "../support/run_command.hpp"
#include "satlayout/thrusters/lp_allocator.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

using namespace satlayout;
using namespace satlayout::testing;

namespace {
std::string example(const std::string& f) { return "'" + source_path("examples/thrusters/" + f) + "'"; }
}  // namespace

TEST(ThrustersCli, AnalyzeTwiceGivesByteIdenticalFiles) {
  const auto dir = temp_dir("thrusters-determinism");
  for (const char* name : {"a", "b"}) {
    const auto r = run_satlayout("thrusters analyze " + example("geo-12.yaml") + " --out '" +
                                 (dir / (std::string(name) + ".json")).string() + "' --svg '" +
                                 (dir / (std::string(name) + ".svg")).string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  for (const char* ext : {".json", ".svg"}) {
    const auto a = read_text(dir / (std::string("a") + ext));
    EXPECT_FALSE(a.empty()) << ext;
    EXPECT_EQ(a, read_text(dir / (std::string("b") + ext))) << ext;
  }
}

TEST(ThrustersCli, AnalyzeReferenceHasContractKeysAndAref) {
  const auto r = run_satlayout("thrusters analyze " + example("reference-6.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"thrusters", "torque_matrix", "positive_spanning", "ams_volume", "max_torque",
                          "capability_radius", "e_min", "single_failure", "per_com", "parasitic_force",
                          "minimum_impulse_bit", "frame"})
    EXPECT_TRUE(j.contains(key)) << key;
  const std::vector<std::vector<double>> A_ref{{-1, 1, -1, 1, 0, 0}, {0, 0, 0, 0, 1, -1}, {-1, 1, 1, -1, 0, 0}};
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 6; ++col) EXPECT_EQ(j["torque_matrix"][row][col].get<double>(), A_ref[row][col]);
  ASSERT_EQ(j["thrusters"].size(), 6u);
  for (const char* key : {"name", "position", "direction", "max_thrust"}) EXPECT_TRUE(j["thrusters"][0].contains(key));
  for (const char* axis : {"+x", "-x", "+y", "-y", "+z", "-z"}) EXPECT_TRUE(j["max_torque"].contains(axis));
  EXPECT_NEAR(j["max_torque"]["+y"].get<double>(), 10, 1e-9);
  EXPECT_NEAR(j["capability_radius"].get<double>(), 10, 1e-9);
  EXPECT_NEAR(j["e_min"]["worst"].get<double>(), 10 * std::sqrt(2.0) * 0.003 / 120, 1e-15);
  EXPECT_EQ(j["e_min"]["per_thruster"].size(), 6u);
  ASSERT_EQ(j["single_failure"].size(), 6u);
  for (const auto& f : j["single_failure"]) {
    EXPECT_TRUE(f.contains("failed") && f.contains("positive_spanning") && f.contains("capability_radius"));
    EXPECT_FALSE(f["positive_spanning"].get<bool>());
  }
  EXPECT_TRUE(j["positive_spanning"].get<bool>());
}

TEST(ThrustersCli, AnalyzeGeo12PerComAndTableAndSvg) {
  const auto dir = temp_dir("thrusters-cli");
  const auto svg = dir / "geo.svg";
  const auto out = dir / "geo.json";
  std::filesystem::remove(svg);
  const auto r = run_satlayout("thrusters analyze " + example("geo-12.yaml") + " --out '" + out.string() +
                               "' --svg '" + svg.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  const auto j = nlohmann::json::parse(read_text(out));
  ASSERT_EQ(j["per_com"].size(), 2u);
  EXPECT_EQ(j["per_com"][0]["torque_matrix"], j["torque_matrix"]);  // top level = nominal CoM
  EXPECT_NE(j["per_com"][1]["torque_matrix"], j["torque_matrix"]);
  EXPECT_TRUE(j["single_failure_tolerant"].get<bool>());
  EXPECT_NE(read_text(svg).find("<svg"), std::string::npos);
  const auto t = run_satlayout("thrusters analyze --format table " + example("tetra-4.yaml"));
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.out.find("capability radius"), std::string::npos);
  EXPECT_NE(t.out.find("C4"), std::string::npos);
}

TEST(ThrustersCli, AllocateEveryMethodMatchesTheLibrary) {
  const auto c = thrusters::read_thruster_config_file(source_path("examples/thrusters/geo-12.yaml"));
  thrusters::LpAllocator lp(thrusters::torque_matrix(c, c.com_B[0]), thrusters::max_thrusts(c));
  const auto expected = lp.allocate(Eigen::Vector3d(1.5, -2, 0.5));
  for (const char* method : {"pinv", "redistributed", "lp"}) {
    const auto r = run_satlayout("thrusters allocate " + example("geo-12.yaml") + " --torque 1.5,-2,0.5 --method " +
                                 method);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    for (const char* key : {"method", "demand", "thrust", "commanded_achieved", "fired_achieved", "commanded_error",
                            "fired_error", "commanded_on_time", "fired_on_time", "fuel", "status"})
      EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["method"], method);
    EXPECT_EQ(j["thrust"].size(), 12u);
    EXPECT_EQ(j["fired_on_time"].size(), 12u);
    double sum = 0, on = 0;
    for (std::size_t i = 0; i < 12; ++i) {
      const double f = j["thrust"][i].get<double>();
      EXPECT_GE(f, 0);
      EXPECT_LE(f, 10);
      sum += f;
      on += j["fired_on_time"][i].get<double>();
    }
    EXPECT_NEAR(j["fuel"].get<double>(), 3.5e-3 * on, 1e-15);
    if (std::string(method) != "pinv") {
      EXPECT_EQ(j["status"], "exact");
      EXPECT_LE(j["commanded_error"].get<double>(), 1e-9);
    }
    if (std::string(method) == "lp") {
      EXPECT_NEAR(sum, expected.thrust.sum(), 1e-12);
    }
  }
  const auto clp = run_satlayout("thrusters allocate " + example("geo-12.yaml") +
                                 " --torque 1.5,-2,0.5 --method lp --lp-solver clp --min-on-time round_up");
  ASSERT_EQ(clp.exit_code, 0) << clp.err;
  EXPECT_NEAR(nlohmann::json::parse(clp.out)["thrust_sum"].get<double>(), expected.thrust.sum(), 1e-9);
}

TEST(ThrustersCli, AllocateShowsCommandedAndFiredSideBySide) {
  // Reference set, (5, 0.1, 0) N*m: T2 = T4 = 2.5 N (50 ms), T5 = 0.1 N (2 ms < t_min = 3 ms).
  struct Case {
    const char* policy;
    double fired_error, fired_on_time, t5;
  };
  for (const Case& k : {Case{"drop", 0.1, 0.1, 0}, Case{"round_up", 0.05, 0.103, 0.003}, Case{"carry", 0.1, 0.1, 0},
                        Case{"reallocate", 0.1, 0.1, 0}}) {
    const auto r = run_satlayout("thrusters allocate " + example("reference-6.yaml") +
                                 " --torque 5,0.1,0 --method redistributed --min-on-time " + k.policy);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["min_on_time_policy"], k.policy);
    EXPECT_EQ(j["status"], "exact");
    EXPECT_LE(j["commanded_error"].get<double>(), 1e-12) << k.policy;
    EXPECT_NEAR(j["commanded_on_time"][4].get<double>(), 0.002, 1e-15) << k.policy;
    EXPECT_NEAR(j["commanded_total_on_time"].get<double>(), 0.102, 1e-14) << k.policy;
    EXPECT_NEAR(j["fired_on_time"][4].get<double>(), k.t5, 1e-15) << k.policy;
    EXPECT_NEAR(j["fired_error"].get<double>(), k.fired_error, 1e-12) << k.policy;
    EXPECT_NEAR(j["fired_total_on_time"].get<double>(), k.fired_on_time, 1e-14) << k.policy;
    EXPECT_NEAR(j["fuel"].get<double>(), 3.5e-3 * k.fired_on_time, 1e-15) << k.policy;
  }
}

TEST(ThrustersCli, AllocateReallocateNamesTheThrustersItSwitchedOff) {
  // The design that gamed the commanded error (tests/thruster_design/data): +X is commanded
  // T1 2.4 ms and T3 2.99999 ms, both dropped, missing 0.33 N*m; reallocate switches T1 off.
  const std::string file = "'" + source_path("tests/thruster_design/data/gamed-study-t.yaml") + "'";
  const auto drop = nlohmann::json::parse(run_satlayout("thrusters allocate " + file + " --torque 5,0,0").out);
  const auto re =
      nlohmann::json::parse(run_satlayout("thrusters allocate " + file + " --torque 5,0,0 --min-on-time reallocate").out);
  EXPECT_NEAR(drop["fired_error"].get<double>(), 0.3291, 1e-4);
  EXPECT_EQ(drop["reallocations"], 0);
  EXPECT_EQ(re["reallocations"], 1);
  EXPECT_EQ(re["switched_off"], nlohmann::json::array({"T1"}));
  EXPECT_EQ(re["thrust"][0].get<double>(), 0.0);
  EXPECT_LT(re["fired_error"].get<double>(), drop["fired_error"].get<double>());
  // Every pulse of the kept round is fired as commanded.
  EXPECT_EQ(re["fired_on_time"], re["commanded_on_time"]);
  EXPECT_NEAR(re["fired_error"].get<double>(), re["commanded_error"].get<double>(), 1e-12);
}

TEST(ThrustersCli, UnattainableDemandIsReportedNotFailed) {
  const auto r = run_satlayout("thrusters allocate " + example("reference-6.yaml") + " --torque 0,30,0 --method lp");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "unattainable");
  EXPECT_NEAR(j["commanded_error"].get<double>(), 20, 1e-9);
}

TEST(ThrustersCli, BadTorqueAndOptionsAreUsageErrors) {
  for (const char* bad : {"1,2", "1,2,3,4", "a,b,c", "1,,3", "1,2,nan", "1,2,3,", "", "1;2;3", "1,2,1e999"}) {
    const auto r = run_satlayout("thrusters allocate " + example("reference-6.yaml") + " --torque '" + bad + "'");
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("--torque"), std::string::npos) << bad << ": " << r.err;
    EXPECT_TRUE(r.out.empty());
  }
  EXPECT_EQ(run_satlayout("thrusters allocate " + example("reference-6.yaml") + " --torque 1,2,3 --method magic")
                .exit_code,
            2);
  EXPECT_EQ(run_satlayout("thrusters allocate " + example("reference-6.yaml") + " --torque 1,2,3 --com 1").exit_code,
            2);
  EXPECT_EQ(run_satlayout("thrusters allocate " + example("reference-6.yaml")).exit_code, 2);
  EXPECT_EQ(run_satlayout("thrusters").exit_code, 2);
  EXPECT_EQ(run_satlayout("thrusters analyze").exit_code, 2);
  EXPECT_EQ(run_satlayout("thrusters analyze /nonexistent.yaml").exit_code, 2);
}

TEST(ThrustersCli, BadConfigFilesExitTwoWithLocation) {
  const std::string head =
      "body: {size: [2, 2, 2], frame_origin: body_centre}\ncom: [0, 0, 0]\n"
      "thruster_defaults: {max_thrust: 10 N, isp: 2845, min_on_time: 3 ms}\nthrusters:\n";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"  - {name: a, position: [1, 0, 0], direction: [0, 0, 0]}\n", ":5:"},
      {"  - {name: a, position: [1, 0, 0], direction: [0, 1, 0], max_thrust: 0}\n", ":5:"},
      {"  - {name: a, position: [1, 0, 0], direction: [0, 1, 0]}\n  - {name: a, position: [1, 0, 0], direction: [0, "
       "1, 0]}\n",
       ":6:"},
      {"  - {name: a, position: [3, 0, 0], direction: [0, 1, 0]}\n", ":5:"},
      {"  - {name: a, position: [1, 0, 0], direction: [0, 1, 0], colour: red}\n", ":5:"},
      {"  - {name: a, position: [1, 0, 0], direction: [.nan, 1, 0]}\n", ":5:"},
  };
  for (const auto& [yaml, where] : cases) {
    const auto file = write_temp_file("thr-case.yaml", head + yaml);
    for (const std::string cmd : {"thrusters analyze '", "thrusters allocate --torque 1,0,0 '"}) {
      const auto r = run_satlayout(cmd + file.string() + "'");
      EXPECT_EQ(r.exit_code, 2) << yaml << r.err;
      EXPECT_NE(r.err.find(file.string() + where), std::string::npos) << yaml << " -> " << r.err;
      EXPECT_TRUE(r.out.empty());
    }
  }
}

TEST(ThrustersCli, AnalyzeWritesPictureAndReportTogetherOrNeither) {
  const auto dir = temp_dir("analyze-set");
  std::filesystem::remove(dir / "pic.svg");
  // The report cannot be written: the picture must not appear either.
  const auto bad = run_satlayout("thrusters analyze '" + source_path("examples/thrusters/reference-6.yaml") +
                                 "' --svg '" + (dir / "pic.svg").string() + "' --out '" +
                                 (dir / "no" / "such" / "report.json").string() + "'");
  EXPECT_EQ(bad.exit_code, 2) << bad.err;  // an unusable output path (issue 39: exit 2 for every command)
  EXPECT_FALSE(std::filesystem::exists(dir / "pic.svg"));
  const auto good = run_satlayout("thrusters analyze '" + source_path("examples/thrusters/reference-6.yaml") +
                                  "' --svg '" + (dir / "pic.svg").string() + "' --out '" +
                                  (dir / "report.json").string() + "'");
  EXPECT_EQ(good.exit_code, 0) << good.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "pic.svg"));
  EXPECT_TRUE(std::filesystem::exists(dir / "report.json"));
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}
