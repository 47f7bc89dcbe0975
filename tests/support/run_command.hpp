#pragma once
// Runs the satlayout program in a shell for end-to-end tests and captures
// its exit status, stdout and stderr.

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace satlayout::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::filesystem::path temp_dir(const std::string& tag) {
  auto dir = std::filesystem::temp_directory_path() / ("satlayout-test-" + tag + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string source_path(const std::string& relative) { return std::string(SATLAYOUT_SOURCE_DIR) + "/" + relative; }

// args is appended to the program path as shell words; `prefix` (e.g.
// "timeout 60 ") goes before the program. Safe to call from several threads.
inline CommandResult run_satlayout_in(const std::string& prefix, const std::string& args) {
  static std::atomic<int> counter{0};
  const auto dir = temp_dir("cmd");
  const int k = counter++;
  const auto out = dir / ("out" + std::to_string(k));
  const auto err = dir / ("err" + std::to_string(k));
  const std::string cmd = prefix + "'" + SATLAYOUT_CLI + "' " + args + " >'" + out.string() + "' 2>'" +
                          err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_text(out);
  r.err = read_text(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

inline CommandResult run_satlayout(const std::string& args) { return run_satlayout_in("", args); }

inline std::filesystem::path write_temp_file(const std::string& name, const std::string& contents) {
  const auto p = temp_dir("files") / name;
  std::ofstream(p, std::ios::binary) << contents;
  return p;
}

}  // namespace satlayout::testing
