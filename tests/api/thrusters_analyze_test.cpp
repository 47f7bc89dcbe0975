// Thruster analysis through the API: one analysis per CoM, about that CoM;
// one picture per --svg, about CoM k; more pictures than CoMs and a broken
// configuration are rejected naming the field; the report carries the source.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "api_test_support.hpp"
#include "satlayout/api/thrusters_analyze.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

using namespace satlayout;
using satlayout::testing::example;
using satlayout::testing::rejected_field;

namespace {
api::ThrusterAnalysisRequest two_coms() {
  auto req = api::read_thruster_analysis_request(example("thrusters/reference-6.yaml"));
  req.config.com_B.push_back(req.config.com_B.front() + Eigen::Vector3d(0, 0, 0.05));
  return req;
}
}  // namespace

TEST(ThrusterAnalysisApi, OneAnalysisPerCoMAboutThatCoM) {
  const auto req = two_coms();
  const auto r = api::run_thruster_analysis(req);
  ASSERT_EQ(r.analyses.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) EXPECT_EQ(r.analyses[k].com_B, req.config.com_B[k]);
  // Moving the CoM changes the arms: the capability about the two points differs.
  EXPECT_NE(r.analyses[0].capability.capability_radius, r.analyses[1].capability.capability_radius);
  const auto j = nlohmann::json::parse(api::thruster_analysis_json_text(r));
  EXPECT_EQ(j["config_file"], req.source);
  ASSERT_EQ(j["per_com"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["per_com"][1]["capability_radius"].get<double>(), r.analyses[1].capability.capability_radius);
}

TEST(ThrusterAnalysisApi, FilesArePicturesPerCoMThenTheReport) {
  const auto r = api::run_thruster_analysis(two_coms());
  const auto files = api::thruster_analysis_files(r, {"a.txt", true, {"launch.svg", "eol.svg"}});
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].first, "launch.svg");
  EXPECT_EQ(files[1].first, "eol.svg");
  EXPECT_NE(files[0].second, files[1].second);  // each draws its own CoM and capability
  EXPECT_EQ(files[2].first, "a.txt");
  EXPECT_EQ(files[2].second, api::thruster_analysis_table_text(r));
  EXPECT_EQ(rejected_field([&] { api::thruster_analysis_files(r, {"", false, {"1.svg", "2.svg", "3.svg"}}); }), "svg");
}

TEST(ThrusterAnalysisApi, ABrokenConfigurationIsRejectedNamingTheField) {
  auto req = two_coms();
  req.config.thrusters[1].max_thrust = 0;
  EXPECT_EQ(rejected_field([&] { api::run_thruster_analysis(req); }), "thrusters[1].max_thrust");
}
