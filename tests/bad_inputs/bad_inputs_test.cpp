// Replays the bad-input corpus (tests/bad_inputs/manifest.tsv, made by
// generate.py) through the satlayout program: every case must give its
// expected exit status and message fragment, within a time limit (no hang),
// without a crash, and an accepted case must print no non-finite number.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <future>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "../support/run_command.hpp"

namespace satlayout::testing {
namespace {

namespace fs = std::filesystem;

struct Case {
  std::string id;
  int exit_code = 0;
  std::string fragment;
  std::string args;
  std::string note;
};

std::vector<Case> read_manifest() {
  std::ifstream in(source_path("tests/bad_inputs/manifest.tsv"));
  std::vector<Case> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cols;
    std::stringstream s(line);
    std::string col;
    while (std::getline(s, col, '\t')) cols.push_back(col);
    if (cols.size() < 4) ADD_FAILURE() << "malformed manifest line: " << line;
    if (cols.size() < 4) continue;
    cases.push_back({cols[0], std::stoi(cols[1]), cols[2], cols[3], cols.size() > 4 ? cols[4] : ""});
  }
  return cases;
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
}

// Scratch folder with the FIFO and the 65 MiB sparse file the manifest names.
struct Scratch {
  fs::path dir = temp_dir("bad-inputs");
  fs::path fifo = dir / "fifo";
  fs::path big = dir / "big.yaml";
  Scratch() {
    fs::remove(fifo);
    ::mkfifo(fifo.c_str(), 0600);
    std::ofstream(big, std::ios::binary).close();
    fs::resize_file(big, (std::uintmax_t{65} << 20));
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

std::string expand(std::string args, const Scratch& scratch) {
  replace_all(args, "{dir}", source_path("tests/bad_inputs"));
  replace_all(args, "{src}", SATLAYOUT_SOURCE_DIR);
  replace_all(args, "{tmp}", scratch.dir.string());
  replace_all(args, "{fifo}", scratch.fifo.string());
  replace_all(args, "{big}", scratch.big.string());
  return args;
}

// What is wrong with one case's run, or "" when it behaved.
std::string check(const Case& c, const CommandResult& r) {
  std::ostringstream why;
  if (r.exit_code == 124) why << "hung (killed after the time limit); ";
  if (r.exit_code != c.exit_code) why << "exit " << r.exit_code << ", expected " << c.exit_code << "; ";
  const std::string all = r.out + r.err;
  if (all.find(c.fragment) == std::string::npos) why << "message lacks '" << c.fragment << "'; ";
  static const std::regex non_finite(R"((^|[^A-Za-z_])(-?nan|-?inf|null)([^A-Za-z_]|$))", std::regex::icase);
  if (r.exit_code == 0 && std::regex_search(r.out, non_finite)) why << "output holds a non-finite number; ";
  if (!why.str().empty()) why << "stderr: " << r.err.substr(0, 400);
  return why.str();
}

// Two at a time: the replay stays within seconds.
std::vector<std::string> run_all(const std::vector<Case>& cases, const Scratch& scratch) {
  std::vector<std::string> problems(cases.size());
  auto worker = [&](std::size_t first) {
    for (std::size_t k = first; k < cases.size(); k += 2) {
      const auto r = run_satlayout_in("timeout 60 ", expand(cases[k].args, scratch));
      problems[k] = check(cases[k], r);
    }
  };
  auto other = std::async(std::launch::async, worker, 1);
  worker(0);
  other.get();
  return problems;
}

TEST(BadInputs, CorpusHasAtLeast300CasesOverEveryReader) {
  const auto cases = read_manifest();
  EXPECT_GE(cases.size(), 300u);
  for (const char* kind : {"-parts-", "-thrusters-", "-allocate-", "-layout-", "-result-", "-maneuver-", "-design-", "-bus-",
                           "-mission-"})
    EXPECT_TRUE(std::any_of(cases.begin(), cases.end(), [&](const Case& c) { return c.id.find(kind) != std::string::npos; }))
        << kind;
}

TEST(BadInputs, EveryCaseGivesItsExitStatusAndMessage) {
  const std::vector<Case> cases = read_manifest();
  const Scratch scratch;
  const auto problems = run_all(cases, scratch);
  for (std::size_t k = 0; k < cases.size(); ++k)
    EXPECT_TRUE(problems[k].empty()) << cases[k].id << ": " << problems[k] << "\n  args: " << cases[k].args;
}


}  // namespace
}  // namespace satlayout::testing
