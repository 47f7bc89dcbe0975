#include "satlayout/core/error.hpp"

#include <gtest/gtest.h>

using namespace satlayout;

TEST(InputError, MessageNamesFileLineKeyValueAndRule) {
  const InputError e({"parts.yaml", 12, 9, "parts[2].mass"}, "-3", "must be positive (kg)");
  EXPECT_STREQ(e.what(), "parts.yaml:12:9: parts[2].mass = -3: must be positive (kg)");
  EXPECT_EQ(e.where().line, 12);
  EXPECT_EQ(e.rule(), "must be positive (kg)");
}

TEST(InputError, LeavesOutUnknownParts) {
  EXPECT_EQ(format_input_error({"f.yaml", 0, 0, ""}, "", "cannot open"), "f.yaml: cannot open");
  EXPECT_EQ(format_input_error({"", 0, 0, "--torque"}, "a,b", "must be 3 numbers"), "--torque = a,b: must be 3 numbers");
}
