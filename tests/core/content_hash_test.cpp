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

TEST(ContentHash, FieldsKeepTheirBoundaries) {
  EXPECT_NE(ContentHash{}.field("ab").field("c").value(), ContentHash{}.field("a").field("bc").value());
  EXPECT_EQ(ContentHash{}.field("ab").field("c").value(), ContentHash{}.field("ab").field("c").value());
}
