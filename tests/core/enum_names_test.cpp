#include "satlayout/core/enum_names.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

enum class Colour { red, green, blue };
constexpr satlayout::EnumNames<Colour, 3> kColourNames{
    "colour", {{{Colour::red, "red"}, {Colour::green, "green"}, {Colour::blue, "light-blue"}}}};
constexpr const auto& enum_names(Colour) { return kColourNames; }

}  // namespace

using satlayout::enum_choices;
using satlayout::enum_name;
using satlayout::find_enum;
using satlayout::parse_enum;

TEST(EnumNames, NameAndParseAreInverse) {
  for (const Colour c : {Colour::red, Colour::green, Colour::blue}) EXPECT_EQ(parse_enum<Colour>(enum_name(c)), c);
  EXPECT_EQ(enum_name(Colour::blue), "light-blue");
  static_assert(enum_name(Colour::green) == "green");
  static_assert(*find_enum<Colour>("red") == Colour::red);
  EXPECT_FALSE(find_enum<Colour>("blue").has_value());
}

TEST(EnumNames, ChoicesKeepTheTableOrder) {
  const auto& words = enum_choices<Colour>();
  ASSERT_EQ(words.size(), 3u);
  EXPECT_EQ(words[0], "red");
  EXPECT_EQ(words[2], "light-blue");
}

TEST(EnumNames, AnUnknownWordNamesWhatAndTheChoices) {
  try {
    (void)parse_enum<Colour>("purple");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "unknown colour 'purple' (red, green, light-blue)");
  }
}
