// The name rule against the regular expression the schemas carry, on names
// that sit on each side of every clause.
#include "satlayout/core/name_rule.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

using satlayout::broken_name_rule;

namespace {

// std::regex has no lookahead in its default grammar: the "only dots" clause apart.
bool matches_schema_pattern(const std::string& s) {
  static const std::regex chars("^[A-Za-z0-9_.-]{1,64}$");
  return std::regex_match(s, chars) && s.find_first_not_of('.') != std::string::npos;
}

}  // namespace

TEST(NameRule, AcceptsWhatThePatternAccepts) {
  for (const std::string& s : std::vector<std::string>{"a", "T1", "north_array", "tank-2.ox", "A.B-C_9", std::string(64, 'z'), ".hidden", "a..b"}) {
    EXPECT_FALSE(broken_name_rule(s).has_value()) << s;
    EXPECT_TRUE(matches_schema_pattern(s)) << s;
  }
}

TEST(NameRule, RefusesWhatThePatternRefusesAndSaysWhy) {
  const std::pair<std::string, std::string> cases[] = {
      {"", "empty"},
      {std::string(65, 'y'), "longer than 64"},
      {std::string("oxi\0diser", 9), "control characters"},
      {"a\tb", "control characters"},
      {"with space", "only letters"},
      {"a/b", "only letters"},
      {"..\\x", "only letters"},
      {"oxydant-\xc3\xa9", "only letters"},
      {".", "only dots"},
      {"..", "only dots"},
  };
  for (const auto& [name, word] : cases) {
    const auto rule = broken_name_rule(name);
    ASSERT_TRUE(rule.has_value()) << name;
    EXPECT_NE(rule->find(word), std::string::npos) << name << ": " << *rule;
    EXPECT_FALSE(matches_schema_pattern(name)) << name;
  }
}
