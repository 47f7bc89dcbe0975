// libFuzzer program for the result reader (scripts/fuzz.sh result SECONDS).
#include "fuzz_entry.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    satlayout::fuzz::result_reader(std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const std::exception& e) {
    // Not a user error: a finding (it would exit 1 in the CLI).
    std::fprintf(stderr, "escaped exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}
