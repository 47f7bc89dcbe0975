// The mission file: its reader on the example, and validate() naming every
// broken rule at once.
#include "satlayout/design/mission.hpp"

#include "satlayout/core/error.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace satlayout;
using namespace satlayout::design;

TEST(Mission, TheExampleReads) {
  const Mission m = read_mission_file(std::string(SATLAYOUT_SOURCE_DIR) + "/examples/geo-comsat.yaml");
  EXPECT_EQ(m.name, "geo-comsat");
  EXPECT_EQ(m.bus_runs, 4);
  ASSERT_EQ(m.maneuvers.size(), 1u);
  EXPECT_EQ(m.maneuvers[0].name, "slew-5deg");
  EXPECT_NEAR(m.pointing_requirement, 0.1 * 3.141592653589793 / 180, 1e-15);
}

TEST(Mission, ValidateNamesEveryBrokenRule) {
  Mission m;
  m.file = "m.yaml";
  m.bus.yaml = "x: 1\n";
  m.com_points = 1;
  m.bus_runs = 0;
  try {
    validate(m);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    std::vector<std::string> keys;
    for (const auto& issue : e.issues()) keys.push_back(issue.where.key);
    EXPECT_EQ(keys, (std::vector<std::string>{"thrusters", "budget.bus_runs", "com_points", "maneuvers",
                                              "requirements.pointing_after_settling"}))
        << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("m.yaml: thrusters: required: a thruster design block\n", 0), 0u) << e.what();
  }
}
