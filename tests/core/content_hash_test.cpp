#include "satlayout/core/content_hash.hpp"

#include <gtest/gtest.h>

using satlayout::ContentHash;

// Published FNV-1a 64-bit test vectors.
TEST(ContentHash, MatchesFnv1aTestVectors) {
  EXPECT_EQ(ContentHash{}.hex(), "cbf29ce484222325");
  EXPECT_EQ(ContentHash{}.add("a").hex(), "af63dc4c8601ec8c");
  EXPECT_EQ(ContentHash{}.add("foobar").hex(), "85944171f73967e8");
}

TEST(ContentHash, AddIsConcatenation) {
  EXPECT_EQ(ContentHash{}.add("foo").add("bar").value(), ContentHash{}.add("foobar").value());
}

// A field is its length in decimal, a colon, then its bytes; the expected
// hashes are FNV-1a 64 of those strings, computed outside this code
// (Python: h ^= byte; h = h * 1099511628211 mod 2^64 from 14695981039346656037).
TEST(ContentHash, FieldIsLengthColonBytes) {
  EXPECT_EQ(ContentHash{}.field("ab").field("c").hex(), "3258ba264f69a13e");   // "2:ab1:c"
  EXPECT_EQ(ContentHash{}.field("a").field("bc").hex(), "55669b0488b5662e");   // "1:a2:bc"
  EXPECT_EQ(ContentHash{}.field("").hex(), "07fc0e07b4bd112f");                // "0:"
  EXPECT_EQ(ContentHash{}.field("").field("").hex(), "6c0dc1f9bab41595");      // "0:0:"
}

TEST(ContentHash, FieldsKeepTheirBoundaries) {
  EXPECT_NE(ContentHash{}.field("ab").field("c").value(), ContentHash{}.field("a").field("bc").value());
  // Plain concatenation loses them: the same bytes, the same hash.
  EXPECT_EQ(ContentHash{}.add("ab").add("c").value(), ContentHash{}.add("a").add("bc").value());
  // An empty field still counts: one empty field is not two.
  EXPECT_NE(ContentHash{}.field("").value(), ContentHash{}.field("").field("").value());
}
