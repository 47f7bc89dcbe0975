#pragma once
// A content hash for caching pipeline stages: the same bytes give the same key
// on every machine. FNV-1a, 64 bit, written as 16 hex digits: a cache key, not
// a security measure (a collision only costs a wrong reuse, and the inputs
// are the user's own files).

#include <cstdint>
#include <string>
#include <string_view>

namespace satlayout {

class ContentHash {
 public:
  ContentHash& add(std::string_view bytes);
  // Adds a separator too, so ("ab","c") and ("a","bc") hash differently.
  ContentHash& field(std::string_view bytes);
  std::uint64_t value() const { return h_; }
  std::string hex() const;

 private:
  std::uint64_t h_ = 14695981039346656037ull;
};

}  // namespace satlayout
