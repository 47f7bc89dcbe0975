// One allocation through the API: the achieved torque of the fired pulses
// recomputed independently from the on-times and the geometry; the demand
// bound and the CoM index are rejected naming their fields.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "api_test_support.hpp"
#include "satlayout/api/thrusters_allocate.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

using namespace satlayout;
using satlayout::testing::example;
using satlayout::testing::rejected_field;

namespace {
api::ThrusterAllocationRequest request() {
  api::ThrusterAllocationRequest req;
  req.config = thrusters::read_thruster_config_file(example("thrusters/reference-6.yaml"));
  req.source = "reference-6.yaml";
  req.torque = {0.5, -1.2, 0.3};
  req.method = thrusters::AllocationMethod::lp;
  return req;
}
}  // namespace

TEST(ThrusterAllocationApi, AchievedTorqueIsThatOfTheFiredPulses) {
  const auto req = request();
  const auto r = api::run_thruster_allocation(req);
  EXPECT_EQ(r.com_B, req.config.com_B.front());
  // Sum over thrusters of (on-time / period) F_max (r - c) x d.
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < req.config.thrusters.size(); ++i) {
    const auto& t = req.config.thrusters[i];
    torque += r.period.fired.on_time[static_cast<Eigen::Index>(i)] / req.config.control_period * t.max_thrust *
              (t.position_B - r.com_B).cross(t.direction_B);
  }
  EXPECT_LT((torque - r.period.fired.achieved).norm(), 1e-9);
  EXPECT_NEAR(r.period.fired_error, (req.torque - torque).norm(), 1e-9);  // the miss is the fired pulses'
  // Commanded and achieved side by side: the commanded thrusts meet the demand.
  EXPECT_LT((r.period.commanded.achieved - req.torque).norm(), 1e-6);
  const auto j = nlohmann::json::parse(api::thruster_allocation_json_text(r));
  EXPECT_EQ(j["config_file"], "reference-6.yaml");
}

TEST(ThrusterAllocationApi, BadDemandOrCoMIndexNamesTheField) {
  auto req = request();
  req.torque = {1e300, 0, 0};
  EXPECT_EQ(rejected_field([&] { req.validate(); }), "torque");
  req.torque = {0, std::nan(""), 0};
  EXPECT_EQ(rejected_field([&] { api::run_thruster_allocation(req); }), "torque");
  req = request();
  req.com_index = 1;  // the file gives one CoM
  EXPECT_EQ(rejected_field([&] { api::run_thruster_allocation(req); }), "com_index");
  // Every broken rule at once, the configuration's too.
  req.torque = {2e9, 0, 0};
  req.config.thrusters[0].max_thrust = -1;
  const auto keys = satlayout::testing::rejected_fields([&] { req.validate(); });
  EXPECT_EQ(keys, (std::vector<std::string>{"thrusters[0].max_thrust", "torque", "com_index"}));
}
