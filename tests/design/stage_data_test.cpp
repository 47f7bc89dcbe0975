// The typed stage data of the pipeline: each type goes to JSON and back
// unchanged (one definition for writer and loader); a record with a key
// missing, a wrong type or a broken rule is refused with a message saying
// what is wrong.
#include <gtest/gtest.h>

#include "satlayout/design/stage_data.hpp"

#include <limits>

using namespace satlayout::design;
using nlohmann::json;

namespace {
BusStageData bus() {
  BusStageData b;
  b.size = {2.4, 2.2, 2.9};
  b.floors = 3;
  b.wet_mass = 2162.2;
  b.capacity = 2600;
  b.margin = 0.168;
  b.required_margin = 0.05;
  b.lateral_hz = 28.5;
  b.lateral_min_hz = 10;
  b.axial_hz = 88.9;
  b.axial_min_hz = 30;
  b.feasible = true;
  b.feasible_runs = 1;
  b.runs = 2;
  b.assignment_method = "milp (CBC)";
  b.stability = {{"g7", -0.27, 0}};
  b.plans = {"floor1.svg"};
  const Mat3 I{{{1956, -0.004, -0.37}, {-0.004, 1631, -0.39}, {-0.37, -0.39, 869.5}}};
  b.path = {{"launch", 1, "stowed", 3657, {0.001, 0.001, 1.2}, I},
            {"orbit, fill 1", 1, "deployed", 3657, {0.001, 0.001, 1.21}, I},
            {"end of life", 0, "deployed", 2162, {0.001, 0.001, 1.28}, I}};
  return b;
}
}  // namespace

TEST(StageData, EveryTypeRoundTripsThroughItsJsonDefinition) {
  const BusStageData b = bus();
  const json j = b;
  EXPECT_EQ(json(stage_data_from_json<BusStageData>(j)), j);
  EXPECT_EQ(j["path"][2]["inertia"][0][1].get<double>(), -0.004);

  ThrusterStageData t{12, 1.63, 1.63, 4e-4, true, 15100, 300, 50, "de", 5, {{"e_min", 0, "<=", 3e-4, 4e-4, "rad", true}}};
  EXPECT_EQ(json(stage_data_from_json<ThrusterStageData>(json(t))), json(t));

  AnalyzeStageData a;
  a.ends = {{"launch", {0, 0, 1.2}, true, 17.5, {1, 2, 3, 4, 5, 6}, 3.7e-4, "T2"},
            {"end of life", {0, 0, 1.3}, true, 17.1, {1, 2, 3, 4, 5, 6}, 3.8e-4, "T4"}};
  EXPECT_EQ(json(stage_data_from_json<AnalyzeStageData>(json(a))), json(a));

  SimulateStageData s;
  s.runs = {{"launch-slew", "launch", "slew", 0.04, 11.5, 277, 0.087, 0.0017, 9.6, 4e-4},
            {"end-of-life-slew", "end-of-life", "slew", 0.05, 12, 300, 0.087, std::nullopt, std::nullopt, 0.01}};
  const json sj = s;
  EXPECT_TRUE(sj["runs"][1]["max_error_after_settling"].is_null());  // never settled: null, as design.json says
  const auto back = stage_data_from_json<SimulateStageData>(sj);
  EXPECT_FALSE(back.runs[1].settling_time.has_value());
  EXPECT_DOUBLE_EQ(*back.runs[0].settling_time, 9.6);
}

TEST(StageData, ADamagedRecordIsRefusedSayingWhatIsWrong) {
  json j = bus();
  j.erase("path");
  try {
    (void)stage_data_from_json<BusStageData>(j);
    FAIL() << "accepted a record without its path";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("path"), std::string::npos) << e.what();
  }
  j = bus();
  j["floors"] = "three";
  EXPECT_THROW((void)stage_data_from_json<BusStageData>(j), std::exception);
  j = bus();
  j["path"].erase(1);  // launch + one orbit point: com_points >= 2 makes at least three
  EXPECT_THROW((void)stage_data_from_json<BusStageData>(j), std::exception);
  j = bus();
  j["path"][0]["mass"] = -1;
  EXPECT_THROW((void)stage_data_from_json<BusStageData>(j), std::exception);
  json a = json{{"ends", json::array()}};
  EXPECT_THROW((void)stage_data_from_json<AnalyzeStageData>(a), std::exception);
  SimulateStageData s;
  s.runs = {{"x", "launch", "m", 0.1, 1, 1, 0.1, 0.1, 1, 0}, {"x", "launch", "m", 0.1, 1, 1, 0.1, 0.1, 1, 0}};
  EXPECT_THROW((void)stage_data_from_json<SimulateStageData>(json(s)), std::exception);  // two runs named x
}
