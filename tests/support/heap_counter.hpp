#pragma once
// Counts calls of the global operator new in a test binary that links the
// object library satlayout_test_heap_counter (tests/CMakeLists.txt), which
// replaces operator new/delete once for the whole program. Used by the tests
// that prove a hot loop does not touch the heap.

namespace satlayout::testing {

// Calls of operator new since the program started.
long heap_allocations();
// Bytes they asked for.
long long heap_bytes();

}  // namespace satlayout::testing
