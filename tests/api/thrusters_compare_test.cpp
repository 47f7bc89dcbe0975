// Fig. 5 through the API: two different configurations on study T's
// demands; each one's per-thruster on-times add up to its total; labels as
// given; fewer than two configurations is rejected naming `configs`.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "api_test_support.hpp"
#include "satlayout/api/thrusters_compare.hpp"
#include "satlayout/thruster_design/design_reader.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

#include <numeric>

using namespace satlayout;
using satlayout::testing::example;
using satlayout::testing::rejected_field;

namespace {
api::ThrusterCompareRequest request() {
  api::ThrusterCompareRequest req;
  req.spec = thruster_design::read_design_spec_file(example("thrusters/study-t.yaml"));
  for (const char* f : {"thrusters/reference-6.yaml", "thrusters/geo-12.yaml"}) {
    auto c = thrusters::read_thruster_config_file(example(f));
    req.configs.push_back({c, api::compare_label(c, f)});
  }
  return req;
}
}  // namespace

TEST(ThrusterCompareApi, OnTimesPerThrusterAddUpToEachTotal) {
  const auto req = request();
  const auto r = api::run_thruster_compare(req);
  const auto& c = r.comparison;
  ASSERT_EQ(c.labels.size(), 2u);
  EXPECT_EQ(c.labels[0], req.configs[0].label);
  EXPECT_EQ(c.thrusters[0].size(), 6u);
  EXPECT_EQ(c.thrusters[1].size(), 12u);
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& per_com = c.evaluations[k].per_com.front();
    ASSERT_EQ(per_com.on_time.size(), c.thrusters[k].size());
    const double sum = std::accumulate(per_com.on_time.begin(), per_com.on_time.end(), 0.0);
    EXPECT_NEAR(sum, per_com.total_on_time, 1e-12 * std::max(1.0, sum)) << k;
  }
  EXPECT_NE(c.evaluations[0].total_on_time, c.evaluations[1].total_on_time);
  const auto files = api::thruster_compare_files(r);
  ASSERT_EQ(files.size(), 2u);
  const auto j = nlohmann::json::parse(files[1].second);
  EXPECT_EQ(files[1].first, "compare.json");
  EXPECT_NE(j.dump().find(c.labels[1]), std::string::npos);
}

TEST(ThrusterCompareApi, LabelsAndValidation) {
  thrusters::ThrusterConfig unnamed;
  EXPECT_EQ(api::compare_label(unnamed, "dir/best.yaml"), "best");
  unnamed.name = "mine";
  EXPECT_EQ(api::compare_label(unnamed, "dir/best.yaml"), "mine");
  auto req = request();
  req.configs.pop_back();
  EXPECT_EQ(rejected_field([&] { api::run_thruster_compare(req); }), "configs");
  req = request();
  req.configs[1].label.clear();
  EXPECT_EQ(rejected_field([&] { req.validate(); }), "configs[1].label");
}
