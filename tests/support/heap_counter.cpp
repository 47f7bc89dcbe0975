// The replacement operator new/delete of heap_counter.hpp. A replacement must
// be defined once per program and not inline, hence its own object library.
#include "heap_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_news{0};
std::atomic<long long> g_bytes{0};
}  // namespace

long satlayout::testing::heap_allocations() { return g_news.load(); }
long long satlayout::testing::heap_bytes() { return g_bytes.load(); }

// The replacements pair malloc with free, which GCC cannot see through
// (a false -Wmismatched-new-delete).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  ++g_news;
  g_bytes += static_cast<long long>(n);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop
