// The stage input files of the pipeline: each carries what the mission and
// the earlier stages set (seed, runs, budget; body box and every CoM; both
// ends; each end's mass properties) and the command that re-runs the stage
// from the out folder names exactly those files.
#include <gtest/gtest.h>

#include "../support/run_command.hpp"
#include "satlayout/design/stage_inputs.hpp"
#include "satlayout/io/spec_node.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

#include <yaml-cpp/yaml.h>

using namespace satlayout;
using namespace satlayout::design;

namespace {
Mission mission() {
  Mission m;
  m.name = "m";
  m.bus = {"launcher: {name: x}\ndetail_layout:\n  optimizer: {seed: 9, runs: 1, iterations: 1000}\n", "bus.yaml"};
  m.bus_runs = 3;
  m.bus_iterations = 50;
  m.thrusters = {"name: t\ndesign: {thrusters: 8, optimizer: {algorithm: de}}\n", "m.yaml"};
  m.maneuvers = {{"slew", {"name: slew\n", "slew.yaml"}}, {"hold", {"name: hold\n", "hold.yaml"}}};
  return m;
}
BusStageData bus() {
  BusStageData b;
  b.size = {2, 1.8, 3};
  b.path = {{"launch", 1, "stowed", 3000, {0.01, 0, 1.2}, {{{900, 0, 0}, {0, 800, 0}, {0, 0, 700}}}},
            {"orbit, fill 1", 1, "deployed", 3000, {0.01, 0, 1.25}, {}},
            {"end of life", 0, "deployed", 2000, {0.02, 0, 1.3}, {{{600, 0, 0}, {0, 500, 0}, {0, 0, 400}}}}};
  return b;
}
thrusters::ThrusterConfig best() {
  return thrusters::read_thruster_config_file(satlayout::testing::source_path("examples/thrusters/reference-6.yaml"));
}
}  // namespace

TEST(StageInputs, BusAndThrusterInputsCarryTheMissionsSettings) {
  const auto b = bus_stage_input(mission(), 7, "stages/bus");
  const YAML::Node opt = YAML::Load(b.text_of("input.yaml"))["detail_layout"]["optimizer"];
  EXPECT_EQ(opt["seed"].as<int>(), 7);
  EXPECT_EQ(opt["runs"].as<int>(), 3);
  EXPECT_EQ(opt["iterations"].as<int>(), 50);
  EXPECT_EQ(b.command, "satlayout layout design stages/bus/input.yaml --out stages/bus");
  EXPECT_NE(b.text_of("input.yaml").find(b.command), std::string::npos);  // the header says how to re-run it

  const auto t = thruster_stage_input(mission(), bus(), 7, "stages/thrusters");
  const YAML::Node y = YAML::Load(t.text_of("input.yaml"));
  EXPECT_EQ(y["body"]["frame_origin"].as<std::string>(), "interface_centre");
  EXPECT_DOUBLE_EQ(y["body"]["size"][2].as<double>(), 3);
  ASSERT_EQ(y["com"].size(), 3u);
  EXPECT_DOUBLE_EQ(y["com"][2][2].as<double>(), 1.3);
  EXPECT_EQ(y["design"]["optimizer"]["seed"].as<int>(), 7);
  EXPECT_EQ(t.command, "satlayout thrusters optimize stages/thrusters/input.yaml --out stages/thrusters");
}

TEST(StageInputs, AnalyzeAndSimulateInputsUseBothEnds) {
  const auto a = analyze_stage_input(best(), bus(), "stages/analyze");
  const auto config = thrusters::read_thruster_config(load_spec_text(a.text_of("input.yaml"), "input.yaml"));
  ASSERT_EQ(config.com_B.size(), 2u);
  EXPECT_DOUBLE_EQ(config.com_B[0].z(), 1.2);
  EXPECT_DOUBLE_EQ(config.com_B[1].z(), 1.3);
  EXPECT_NE(a.command.find("--svg stages/analyze/launch.svg --svg stages/analyze/end-of-life.svg"), std::string::npos);

  const auto s = simulate_stage_input(mission(), best(), bus(), "stages/simulate");
  ASSERT_EQ(s.cases.size(), 4u);  // two manoeuvres at two ends
  EXPECT_EQ(s.cases[0].name, "launch-slew");
  EXPECT_EQ(s.cases[3].name, "end-of-life-hold");
  const auto eol = thrusters::read_thruster_config(load_spec_text(s.text_of("end-of-life.yaml"), "eol.yaml"));
  ASSERT_TRUE(eol.mass_properties.has_value());
  EXPECT_DOUBLE_EQ(eol.mass_properties->mass, 2000);
  EXPECT_DOUBLE_EQ(eol.mass_properties->inertia_C(2, 2), 400);
  EXPECT_DOUBLE_EQ(eol.com_B.front().z(), 1.3);
  EXPECT_EQ(s.text_of("maneuver-hold.yaml"), "name: hold\n");
  // The stage's command runs every case; input.yaml lists them one by one.
  const YAML::Node runs = YAML::Load(s.text_of("input.yaml"))["runs"];
  ASSERT_EQ(runs.size(), 4u);
  std::string all;
  for (const auto& r : runs) all += (all.empty() ? "" : " && ") + r["command"].as<std::string>();
  EXPECT_EQ(all, s.command);
  EXPECT_EQ(runs[0]["command"].as<std::string>(),
            "satlayout thrusters simulate stages/simulate/launch.yaml stages/simulate/maneuver-slew.yaml --out "
            "stages/simulate/launch-slew");
  EXPECT_THROW((void)s.text_of("nothing.yaml"), std::logic_error);
}
