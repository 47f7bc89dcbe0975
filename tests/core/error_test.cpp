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

TEST(InputError, SeveralIssuesOneALine) {
  const InputError e(std::vector<InputIssue>{{{"a.yaml", 3, 5, "x"}, "1", "must be 2"}, {{"a.yaml", 0, 0, "y"}, "", "is missing"}});
  EXPECT_STREQ(e.what(), "a.yaml:3:5: x = 1: must be 2\na.yaml: y: is missing");
  EXPECT_EQ(e.issues().size(), 2u);
  EXPECT_EQ(e.where().key, "x");
  EXPECT_THROW(InputError(std::vector<InputIssue>{}), std::logic_error);
}
