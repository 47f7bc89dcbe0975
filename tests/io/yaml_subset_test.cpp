#include "satlayout/io/yaml_subset.hpp"

#include <gtest/gtest.h>

#include "satlayout/core/error.hpp"
#include "satlayout/io/spec_node.hpp"

using namespace satlayout;

namespace {

// "line:column: rule" of the refusal, or "" when the text is accepted.
std::string refusal(const std::string& text) {
  try {
    load_spec_text(text, "t.yaml");
  } catch (const InputError& e) {
    return std::to_string(e.where().line) + ":" + std::to_string(e.where().column) + ": " + e.rule();
  }
  return "";
}

}  // namespace

TEST(YamlSubset, AcceptsMapsListsScalarsAndQuotedText) {
  EXPECT_EQ(refusal("a: 1\nb: [1, 2, {c: 'x'}]\nd: \"y\"\ne:\n  - f: g\n"), "");
  EXPECT_EQ(refusal("# only a comment\n"), "");
  EXPECT_EQ(refusal("name: \"caf\xc3\xa9 \xe4\xb8\xad\"\n"), "");
}

TEST(YamlSubset, RefusesComplexKeysWithTheirLocation) {
  EXPECT_EQ(refusal("a: 1\n? [a, b]\n: 1\n"), "2:3: a map key must be a plain name, not a list or a map (complex key)");
  EXPECT_NE(refusal("? {x: 1}\n: 2\n").find("complex key"), std::string::npos);
  EXPECT_NE(refusal("~: 1\n").find("not null"), std::string::npos);
}

TEST(YamlSubset, RefusesTagsAnchorsAliasesAndSecondDocuments) {
  EXPECT_EQ(refusal("a: !!str 5\n"), "1:4: YAML tags are not supported");
  EXPECT_NE(refusal("a: !mine 5\n").find("tags"), std::string::npos);
  EXPECT_NE(refusal("a: &x 5\n").find("anchors"), std::string::npos);
  EXPECT_NE(refusal("a: [1]\nb: *x\n").find("aliases"), std::string::npos);
  EXPECT_NE(refusal("a: &x [1]\nb: *x\n").find("anchors"), std::string::npos);
  EXPECT_NE(refusal("a: 1\n---\nb: 2\n").find("one YAML document"), std::string::npos);
}

TEST(YamlSubset, RefusesBadTextAndDeepNesting) {
  EXPECT_EQ(refusal("a: \"x\\0y\"\n"), "1:4: text must not contain a NUL character");
  EXPECT_EQ(refusal("a: caf\xe9\n"), "1:4: text must be valid UTF-8");
  EXPECT_NE(refusal("k\xff: 1\n").find("UTF-8"), std::string::npos);
  EXPECT_NE(refusal("a: " + std::string(kMaxScalarBytes + 1, 'x') + "\n").find("longer than"), std::string::npos);
  EXPECT_EQ(refusal("a: " + std::string(kMaxScalarBytes, 'x') + "\n"), "");
  EXPECT_NE(refusal("a: " + std::string(100, '[') + std::string(100, ']') + "\n").find("nest deeper"),
            std::string::npos);
  EXPECT_EQ(refusal("a: " + std::string(kMaxYamlDepth - 1, '[') + std::string(kMaxYamlDepth - 1, ']') + "\n"), "");
}

TEST(YamlSubset, SyntaxErrorsWinOverSubsetViolationsTheyCause) {
  // An unclosed '{' first reads as a complex key; the parser's error is the useful one.
  EXPECT_NE(refusal("{\"a\": [1, 2], \"b\": {\"c\": [3").find("YAML syntax"), std::string::npos);
}

TEST(YamlSubset, Utf8Validator) {
  EXPECT_TRUE(is_valid_utf8("plain ascii"));
  EXPECT_TRUE(is_valid_utf8("\xc3\xa9\xe2\x82\xac\xf0\x9f\x9b\xb0"));  // e-acute, euro, satellite
  EXPECT_FALSE(is_valid_utf8("\x80"));              // lone continuation byte
  EXPECT_FALSE(is_valid_utf8("\xc0\xaf"));          // overlong '/'
  EXPECT_FALSE(is_valid_utf8("\xed\xa0\x80"));      // UTF-16 surrogate
  EXPECT_FALSE(is_valid_utf8("\xf4\x90\x80\x80"));  // above U+10FFFF
  EXPECT_FALSE(is_valid_utf8("\xe2\x82"));          // truncated
  EXPECT_FALSE(is_valid_utf8("\xff"));
}

TEST(YamlSubset, RefusesControlBytesAndStrayCommasBeforeTheParserLoopsOnThem) {
  // Each of these made yaml-cpp 0.7 loop without end (found by fuzzing).
  EXPECT_EQ(refusal(std::string(", #\0\x86" "A", 6)),
            "1:4: the file must be UTF-8 text without control characters (found byte 0x00)");
  for (const char* text : {",arts:", " ,", "\n,a", "# c\n,a", "[a, b]\n,", "{a: 1} ,", "[a],b", "'x'\n,", "\"x\"\n,",
                           "a: 1\n---\n,", "''''-''[a]\n,'", "  , 1, 0]}",
                           "[a]',', a", "a: ,b"})
    EXPECT_NE(refusal(text).find("',' outside a flow list or map"), std::string::npos) << text;
  for (const char* text : {"&x a\n,", " !1,", "&\x9c" "c)rc,e", "a: *b", "- !!str x", "' '!oboe9722,\n  s",
                           "\"^0\" \" 46 \"!!scylin,der!!sNUhac"})
    EXPECT_NE(refusal(text).find("not supported"), std::string::npos) << text;
  // Commas and marks that are fine: in flow collections, quoted or plain text, comments.
  EXPECT_EQ(refusal("a: [1, 2]\nb: {c: 1, d: 2}\ne: x, y\nf: 'p, q'\ng: \"r, s\" # t, u\nh: it's, fine\n"
                    "i: wow! & more * stars\n"),
            "");
}

TEST(YamlSubset, StopsAParserThatEmitsNodesWithoutEnd) {
  // yaml-cpp 0.7 emitted null nodes without end on this text (found by fuzzing).
  const std::string text = "''<p\xfe" "\xff" "aleages*m/sad).\nnamceap\xff" "\xe2" "&a ns*m/rad).\nnamceap\xff" "\xe2" "&a nazleag\xd5" "\x8c" "\x92" "\x91" "\nnamppedages d).\n? m\xff" "es*m/rad).\nnamce\x9f" "\x85" "\xff" "\xff" "&a  \n\nr\nr\xff" "\xfe" "\xff" "'";
  // The refusal is the first violation seen before the guard stopped the parser.
  EXPECT_EQ(refusal(text), "1:3: a file must hold one YAML document (found a second '---')");
}

// Issue 39: a file's nodes are bounded, counted on the parser's events
// before a tree is built (a 57 MiB flow list grew to 5.9 GB as a tree).
TEST(YamlSubset, BoundsTheNodesOfAFileBeforeATreeIsBuilt) {
  const auto list_of = [](std::size_t items) {
    std::string t = "a: [";
    for (std::size_t k = 0; k + 1 < items; ++k) t += "1,";
    return t + "1]\n";
  };
  EXPECT_EQ(refusal(list_of(100'000)), "");
  // The map, its key, the list and the items: one node past the bound.
  const std::string r = refusal(list_of(kMaxYamlNodes - 2));
  EXPECT_NE(r.find("at most 1000000 YAML nodes"), std::string::npos) << r;
  EXPECT_EQ(r.rfind("1:", 0), 0u) << "the line of the node past the bound: " << r;
}
