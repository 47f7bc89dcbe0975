#include "satlayout/io/json_output.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace satlayout;

TEST(JsonOutput, NamesTheFirstNonFiniteField) {
  nlohmann::json j = {{"mass", 1.0}, {"inertia_C", {{1.0, 0.0}, {0.0, NAN}}}, {"name", "x"}};
  EXPECT_EQ(first_non_finite_field(j), "inertia_C[1][1]");
  j["inertia_C"][1][1] = 2.0;
  EXPECT_EQ(first_non_finite_field(j), std::nullopt);
  j["error"] = std::numeric_limits<double>::infinity();
  try {
    dump_checked_json(j, "the allocation");
    FAIL() << "a non-finite number was written";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("the allocation: the field 'error'"), std::string::npos) << e.what();
  }
}

TEST(JsonOutput, FiniteDocumentIsDumpedAsIs) {
  const nlohmann::json j = {{"a", {1, 2.5, -1e308}}, {"b", nullptr}};
  EXPECT_EQ(dump_checked_json(j, "x"), j.dump(2) + "\n");
}
