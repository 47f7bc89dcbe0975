// Replays every file of the fuzzing corpus (fuzz/corpus/<target>/, with the
// minimised findings), the bundled examples and the bad-input corpus through
// the same entry points the libFuzzer programs use. Built with the normal
// compiler, so the ASan + UBSan build (SATLAYOUT_SANITIZE) replays it too.
// An input passes when it is accepted or rejected with an InputError; any
// other exception fails the test, naming the file.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_entry.hpp"

namespace satlayout::fuzz {
namespace {

namespace fs = std::filesystem;

std::string source(const std::string& rel) { return std::string(SATLAYOUT_SOURCE_DIR) + "/" + rel; }

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The seed folders of a target, as scripts/fuzz.sh passes them.
std::vector<fs::path> corpus_dirs(const std::string& target) {
  std::vector<fs::path> dirs{source("fuzz/corpus/" + target)};
  if (target == "parts") dirs.push_back(source("examples/parts"));
  if (target == "thrusters") dirs.push_back(source("examples/thrusters"));
  if (target == "layout") dirs.push_back(source("examples/layout"));
  const std::string bad = target == "thrusters" ? "thrusters" : target;
  dirs.push_back(source("tests/bad_inputs/" + bad));
  if (target == "thrusters") dirs.push_back(source("tests/bad_inputs/allocate"));
  return dirs;
}

class CorpusReplay : public ::testing::TestWithParam<std::string> {};

TEST_P(CorpusReplay, EveryFileIsAcceptedOrRejectedAsInputError) {
  std::size_t files = 0, accepted = 0;
  for (const auto& dir : corpus_dirs(GetParam())) {
    if (!fs::is_directory(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (!entry.is_regular_file()) continue;
      ++files;
      try {
        if (run_target(GetParam(), read_bytes(entry.path())) == Verdict::accepted) ++accepted;
      } catch (const std::exception& e) {
        ADD_FAILURE() << entry.path() << ": escaped " << e.what();
      }
    }
  }
  // Both outcomes occur: the corpus holds valid and invalid inputs.
  EXPECT_GT(files, 10u);
  EXPECT_GT(accepted, 0u);
  EXPECT_LT(accepted, files);
}

INSTANTIATE_TEST_SUITE_P(Targets, CorpusReplay, ::testing::Values("parts", "thrusters", "layout", "result"));

}  // namespace
}  // namespace satlayout::fuzz
