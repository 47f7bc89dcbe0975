#pragma once
// The fuzzing entry points (docs/hardening.md): one per reader, each taking
// the bytes of an input file. The libFuzzer programs (fuzz_<target>.cpp,
// built with -DSATLAYOUT_FUZZ=ON and clang) and the corpus replay test
// (tests/fuzz, built in every build) call the same functions.
//
// A run either accepts the input, computing what the command would (mass
// properties, the thruster analysis about the nominal CoM, the layout problem
// or the exact verification) and checking the output holds only finite
// numbers, or rejects it with InputError/UsageError. Anything else escapes:
// for the fuzzer a finding, for the replay test a failure.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace satlayout::fuzz {

enum class Verdict { accepted, rejected };

Verdict parts_reader(std::string_view bytes);
Verdict thruster_reader(std::string_view bytes);
Verdict layout_reader(std::string_view bytes);
Verdict result_reader(std::string_view bytes);

// The targets by name: "parts", "thrusters", "layout", "result".
std::vector<std::string> target_names();
Verdict run_target(const std::string& name, std::string_view bytes);

}  // namespace satlayout::fuzz
