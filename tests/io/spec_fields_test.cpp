#include "satlayout/io/spec_fields.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace satlayout;

TEST(SpecFields, AKeyDeclaredTwiceOrAVariantOfAnUndeclaredKeyIsABug) {
  EXPECT_THROW(MapDef("m", "m", {req("a", fields::number(), "a"), opt("a", fields::text(), "a")}), std::logic_error);
  EXPECT_THROW(MapDef("m", "m", {req("shape", fields::choice({"x"}), "s")}, "shape", {{"x", {"shape", "radius"}, {}}}),
               std::logic_error);
}

TEST(SpecFields, BoundsHoldAsDeclared) {
  const auto positive = fields::quantity(dim::mass).positive();
  EXPECT_EQ(positive.bounds.rule, "must be positive (kg)");
  EXPECT_FALSE(positive.bounds.holds(0));
  EXPECT_TRUE(positive.bounds.holds(1e-300));
  const auto share = fields::number().in_open_right(0, 0.3, "r");
  EXPECT_TRUE(share.bounds.holds(0));
  EXPECT_FALSE(share.bounds.holds(0.3));
  const auto count = fields::integer().in(1, 8, "r");
  EXPECT_TRUE(count.bounds.holds(8));
  EXPECT_FALSE(count.bounds.holds(9));
  EXPECT_TRUE(fields::number().bounds.empty());
}

TEST(SpecFields, TypesDescribeThemselvesForMessages) {
  EXPECT_EQ(fields::quantity(dim::force).describe(), "quantity (N)");
  EXPECT_EQ(fields::list(fields::vec3(dim::length)).describe(), "list of vec3 (m)");
  EXPECT_EQ(fields::integer_or_auto(1, 64, "r").describe(), "one of [integer | choice (auto)]");
}

TEST(SpecFields, AMapCanBeAnotherLessSomeKeys) {
  static const MapDef base{"base", "base", {req("body", fields::text(), "b"), opt("com", fields::text(), "c"),
                                            req("design", fields::text(), "d")}};
  static const MapDef less{"less", "less", base.fields_without({"body", "com"})};
  ASSERT_EQ(less.fields.size(), 1u);
  EXPECT_EQ(less.fields[0].key, "design");
  EXPECT_EQ(less.keys(), std::vector<std::string_view>{"design"});
  EXPECT_EQ(less.as_type.map, &less);
  EXPECT_EQ(base.find("com")->required, false);
  EXPECT_EQ(base.find("nothing"), nullptr);
}
