#include "satlayout/harness/harness_reader.hpp"

#include <gtest/gtest.h>

using namespace satlayout;
using namespace satlayout::harness;

namespace {

std::string error_of(const std::string& text) {
  try {
    read_harness(load_spec_text(text, "h.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(HarnessReader, TheExampleReads) {
  const HarnessSpec s = read_harness_file(std::string(SATLAYOUT_SOURCE_DIR) + "/examples/harness/connections.yaml");
  EXPECT_DOUBLE_EQ(s.routing_factor, 1.3);
  ASSERT_EQ(s.connections.size(), 4u);
  EXPECT_EQ(s.connections[0].from, "PCU");
  EXPECT_EQ(s.connections[0].type, ConnectionType::power);
  EXPECT_DOUBLE_EQ(s.connections[0].linear_mass, 0.12);
  EXPECT_EQ(s.connections[2].type, ConnectionType::data);
  EXPECT_EQ(s.connections[2].lines, 4);
  EXPECT_DOUBLE_EQ(s.connections[2].line_mass, 0.009);
  EXPECT_DOUBLE_EQ(s.connections[2].linear_mass, 0.036);
  EXPECT_DOUBLE_EQ(read_harness(load_spec_text("connections: []\n", "h.yaml")).routing_factor, 1.3);
}

TEST(HarnessReader, BadInputIsNamedAtItsLine) {
  EXPECT_EQ(error_of("connections:\n  - {from: A, to: B, type: power}\n"),
            "h.yaml:2:5: connections[0] = {...}: give either linear_mass or lines with line_mass");
  EXPECT_EQ(error_of("connections:\n  - {from: A, to: B, type: power, linear_mass: 1 kg/m, lines: 2}\n"),
            "h.yaml:2:5: connections[0] = {...}: give either linear_mass or lines with line_mass");
  EXPECT_EQ(error_of("connections:\n  - {from: A, to: B, type: fibre, linear_mass: 1 kg/m}\n"),
            "h.yaml:2:28: connections[0].type = fibre: must be one of: power, data");
  EXPECT_EQ(error_of("connections:\n  - {from: A, to: B, type: data, linear_mass: 3 kg}\n"),
            "h.yaml:2:47: connections[0].linear_mass = 3 kg: unit 'kg' has dimension kg, expected kg/m (m^-1*kg)");
  EXPECT_EQ(error_of("routing_factor: 0.8\nconnections: []\n"), "h.yaml:1:17: routing_factor = 0.8: must lie in [1, 3]");
  EXPECT_EQ(error_of("connections:\n  - {from: A, to: A, type: data, linear_mass: 1 kg/m}\n"),
            "h.yaml:2:19: connections[0].to = A: must be another unit than `from`");
}
