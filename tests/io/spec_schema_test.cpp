#include "satlayout/io/spec_schema.hpp"

#include "satlayout/core/name_rule.hpp"

#include <gtest/gtest.h>

#include <regex>

using namespace satlayout;

namespace {

bool matches(const std::string& pattern, const std::string& text) {
  return std::regex_search(text, std::regex(pattern, std::regex::ECMAScript));
}

const MapDef& part_like() {
  static const MapDef def{"part_like",
                          "a part-like map",
                          {req("name", fields::name(), "its name"),
                           req("shape", fields::choice({"box", "point"}), "box or point"),
                           req("mass", fields::quantity(dim::mass).positive(), "mass [kg]"),
                           opt("size", fields::vec3(dim::length).above(0, "every side positive"), "edges [m]"),
                           opt("count", fields::integer_or_auto(1, 64, "r"), "how many")},
                          "shape",
                          {{"box", {"name", "shape", "mass", "size", "count"}, {"size"}},
                           {"point", {"name", "shape", "mass"}, {}}}};
  return def;
}

}  // namespace

TEST(SpecSchema, AQuantityPatternTellsASingleUnitsDimension) {
  const std::string force = quantity_pattern(dim::force);
  for (const char* ok : {"10", "10 N", "10N", "2.5 kN", "-3e2 mN", " 7 N ", "1 kg*m/s^2", "5 N*m/m"})
    EXPECT_TRUE(matches(force, ok)) << ok;
  for (const char* bad : {"10 kg", "10 m", "N", "ten N", "10 N N", "10 newton", "10 N*", "1 s^-1"})
    EXPECT_FALSE(matches(force, bad)) << bad;
  const std::string frequency = quantity_pattern(dim::frequency);
  EXPECT_TRUE(matches(frequency, "10 Hz"));
  EXPECT_TRUE(matches(frequency, "10 s^-1"));
  EXPECT_FALSE(matches(frequency, "10 s"));
  const std::string area = quantity_pattern(dim::area);
  EXPECT_TRUE(matches(area, "3 mm^2"));
  EXPECT_FALSE(matches(area, "3 mm"));
  const std::string volume = quantity_pattern(dim::volume);
  EXPECT_TRUE(matches(volume, "749 L"));
  EXPECT_TRUE(matches(volume, "0.7 m^3"));
  const std::string angle = quantity_pattern(dim::angle);
  for (const char* ok : {"5 deg", "0.1 rad", "3 mrad", "10 arcsec", "1 rev"}) EXPECT_TRUE(matches(angle, ok)) << ok;
  EXPECT_FALSE(matches(angle, "5 m"));
  EXPECT_TRUE(matches(number_pattern(), "1e-6"));
  EXPECT_FALSE(matches(number_pattern(), "1 m"));
}

TEST(SpecSchema, AMapBecomesAClosedObjectWithItsRequiredKeysAndVariants) {
  const auto j = json_schema(part_like(), "parts");
  EXPECT_EQ(j["$schema"], "https://json-schema.org/draft/2020-12/schema");
  EXPECT_EQ(j["title"], "parts");
  EXPECT_EQ(j["type"], "object");
  EXPECT_EQ(j["additionalProperties"], false);
  EXPECT_EQ(j["required"], nlohmann::json({"name", "shape", "mass"}));
  EXPECT_EQ(j["properties"]["mass"]["exclusiveMinimum"], 0);
  EXPECT_EQ(j["properties"]["mass"]["$ref"], "#/$defs/quantity_kg");
  EXPECT_EQ(j["properties"]["mass"]["description"], "mass [kg]");
  EXPECT_EQ(j["properties"]["shape"]["enum"], nlohmann::json({"box", "point"}));
  EXPECT_EQ(j["properties"]["size"]["minItems"], 3);
  EXPECT_EQ(j["properties"]["size"]["items"]["exclusiveMinimum"], 0);
  EXPECT_EQ(j["properties"]["count"]["anyOf"][1]["enum"], nlohmann::json({"auto"}));
  EXPECT_EQ(j["properties"]["count"]["anyOf"][0]["maximum"], 64);
  EXPECT_EQ(j["$defs"]["quantity_kg"]["anyOf"][0]["maximum"], 1e6);  // the physical bound
  ASSERT_EQ(j["allOf"].size(), 2u);
  EXPECT_EQ(j["allOf"][1]["if"]["properties"]["shape"]["const"], "point");
  EXPECT_EQ(j["allOf"][1]["then"]["propertyNames"]["enum"], nlohmann::json({"name", "shape", "mass"}));
  EXPECT_EQ(j["allOf"][0]["then"]["required"], nlohmann::json({"size"}));
}

TEST(SpecSchema, NestedMapsAreDefinedOnceAndTheTextIsStable) {
  static const MapDef root{"root", "root",
                           {req("a", fields::map(part_like()), "one"),
                            opt("b", fields::list(fields::map(part_like())), "more")}};
  const auto j = json_schema(root, "root");
  EXPECT_EQ(j["properties"]["a"]["$ref"], "#/$defs/part_like");
  EXPECT_EQ(j["properties"]["b"]["items"]["$ref"], "#/$defs/part_like");
  EXPECT_TRUE(j["$defs"].contains("part_like"));
  const std::string text = json_schema_text(root, "root");
  EXPECT_EQ(text, json_schema_text(root, "root"));
  EXPECT_EQ(text.back(), '\n');
  static const MapDef clash{"part_like", "another map of the same name", {opt("x", fields::number(), "x")}};
  static const MapDef both{"both", "both", {req("a", fields::map(part_like()), "a"), req("b", fields::map(clash), "b")}};
  EXPECT_THROW(json_schema(both, "both"), std::logic_error);
}

TEST(SpecSchema, ADictionaryIsAnObjectOfNamedValuesAndCelsiusStandsAlone) {
  static const MapDef def{"modes_root", "modes",
                          {req("modes", fields::dictionary(fields::quantity(dim::power).non_negative()).items(1, std::nullopt, "r"),
                               "per mode")}};
  const auto j = json_schema(def, "modes");
  const auto& m = j["properties"]["modes"];
  EXPECT_EQ(m["type"], "object");
  EXPECT_EQ(m["minProperties"], 1);
  EXPECT_EQ(m["additionalProperties"]["$ref"], "#/$defs/quantity_W");
  EXPECT_EQ(m["additionalProperties"]["minimum"], 0);
  EXPECT_EQ(m["propertyNames"]["pattern"], std::string(satlayout::kNamePattern));  // a key is a name
  const std::string t = quantity_pattern(dim::temperature);
  for (const char* ok : {"300", "300 K", "-10 degC", "20degC", "1500 mK"}) EXPECT_TRUE(matches(t, ok)) << ok;
  for (const char* bad : {"10 degC^2", "10 m", "10 kdegC"}) EXPECT_FALSE(matches(t, bad)) << bad;
  const std::string g = quantity_pattern(dim::thermal_conductance);
  EXPECT_TRUE(matches(g, "5 W/K"));
  EXPECT_FALSE(matches(g, "5 W/degC"));  // the reader refuses it too
}
