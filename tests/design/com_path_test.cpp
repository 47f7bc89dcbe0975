// The CoM path on study L's bus (short annealing): launch is the bus's
// launch condition, the end of life its nominal one; the mass falls
// linearly with the fill between them; labels and array states as the
// rule says.
#include <gtest/gtest.h>

#include "../support/run_command.hpp"
#include "satlayout/bus/bus_spec_reader.hpp"
#include "satlayout/design/com_path.hpp"
#include "satlayout/io/spec_node.hpp"

using namespace satlayout;
using namespace satlayout::design;

TEST(CoMPath, EndsAreTheBusConditionsAndTheMassFallsLinearlyWithTheFill) {
  std::string text = satlayout::testing::read_text(satlayout::testing::source_path("examples/layout/geo-comsat.yaml"));
  text.replace(text.find("iterations: 1000"), 16, "iterations: 20");
  const auto spec = bus::read_bus_spec(load_spec_text(text, "geo-comsat.yaml"));
  bus::BusDesignOptions o;
  const auto design = bus::design_bus(spec, o);
  const auto path = com_path(spec, design, 4);
  ASSERT_EQ(path.size(), 5u);
  const auto& launch = design.conditions.launch;
  const auto& eol = design.conditions.nominal;
  EXPECT_EQ(path.front().label, "launch");
  EXPECT_EQ(path.front().arrays, "stowed");
  EXPECT_NEAR(path.front().mass, launch.mass, 1e-9);
  EXPECT_EQ(path.back().label, "end of life");
  EXPECT_EQ(path.back().arrays, "deployed");
  EXPECT_DOUBLE_EQ(path.back().fill, 0);
  EXPECT_NEAR(path.back().mass, eol.mass, 1e-9);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(path.front().com[static_cast<std::size_t>(i)], launch.com_B[i], 1e-12);
    EXPECT_NEAR(path.back().com[static_cast<std::size_t>(i)], eol.com_B[i], 1e-12);
    EXPECT_NEAR(path.back().inertia[static_cast<std::size_t>(i)][static_cast<std::size_t>(i)], eol.inertia_C(i, i), 1e-9);
  }
  for (std::size_t k = 1; k < path.size(); ++k) {
    EXPECT_DOUBLE_EQ(path[k].fill, 1.0 - static_cast<double>(k - 1) / 3);
    EXPECT_NEAR(path[k].mass, eol.mass + path[k].fill * (launch.mass - eol.mass), 1e-9) << k;
  }
  EXPECT_EQ(path[2].label, "orbit, fill 0.667");
  EXPECT_THROW(com_path(spec, design, 1), std::invalid_argument);
}
