// SIGINT/SIGTERM during `layout optimize --runs 20` (issue 11 item 4): the
// finished runs are written, marked interrupted, exit 130; a second signal
// exits at once without writing.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "../support/run_command.hpp"

using namespace satlayout::testing;

namespace {

// Starts `satlayout layout optimize SPEC --runs 20 --quiet --out DIR`.
pid_t start_optimize(const std::string& spec, const std::filesystem::path& out) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execl(SATLAYOUT_CLI, SATLAYOUT_CLI, "layout", "optimize", spec.c_str(), "--seed", "1", "--runs", "20", "--quiet",
          "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// Processor time the child has used [s] (utime + stime from /proc), so the
// wait does not depend on how loaded the machine is.
double cpu_seconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  std::getline(in, line);
  const auto close = line.rfind(')');
  if (close == std::string::npos) return 0;
  std::istringstream rest(line.substr(close + 2));
  std::string field;
  long long utime = 0, stime = 0;
  for (int k = 3; k <= 15 && rest >> field; ++k) {
    if (k == 14) utime = std::stoll(field);
    if (k == 15) stime = std::stoll(field);
  }
  return static_cast<double>(utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

int wait_exit_code(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

const std::string kTeng = source_path("examples/layout/teng-2010.yaml");

}  // namespace

TEST(LayoutInterrupt, SigintKeepsTheFinishedRunsAndExits130) {
  // How long a run takes depends on the build (a sanitized one is ~15x
  // slower), so the wait is measured on this build: the mean processor time of
  // the first two runs, which the 20-run job also makes.
  const auto calibration = temp_dir("interrupt-calibration") / "out";
  const auto two = run_satlayout("layout optimize '" + kTeng + "' --seed 1 --runs 2 --quiet --out '" +
                                 calibration.string() + "'");
  ASSERT_EQ(two.exit_code, 0) << two.err;
  const auto timing = nlohmann::json::parse(read_text(calibration / "timing.json"));
  double mean_run_cpu = 0;
  for (const auto& run : timing["runs"]) mean_run_cpu += run["cpu_seconds"].get<double>() / 2;
  ASSERT_GT(mean_run_cpu, 0);

  const auto out = temp_dir("interrupt") / "out";
  std::filesystem::remove_all(out);
  const pid_t pid = start_optimize(kTeng, out);
  ASSERT_GT(pid, 0);
  // Five mean runs of processor time: on two threads each has finished two or
  // so (Teng's runs differ by at most ~2x), and 20 runs are far from done.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (cpu_seconds(pid) < 5 * mean_run_cpu && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(pid, SIGINT);
  EXPECT_EQ(wait_exit_code(pid), 130);
  ASSERT_TRUE(std::filesystem::exists(out / "result.json"));
  EXPECT_TRUE(std::filesystem::exists(out / "timing.json"));
  const auto j = nlohmann::json::parse(read_text(out / "result.json"));
  EXPECT_TRUE(j["interrupted"].get<bool>());
  EXPECT_EQ(j["runs_requested"].get<int>(), 20);
  const auto finished = j["runs"].size();
  EXPECT_GE(finished, 1u);
  EXPECT_LT(finished, 20u);
  EXPECT_EQ(j["statistics"]["runs"].get<std::size_t>(), finished);
  for (std::size_t k = 0; k < finished; ++k) EXPECT_EQ(j["runs"][k]["seed"].get<std::size_t>(), 1 + k);
  // What was written is a complete, checkable result.
  const auto check = run_satlayout("layout check --quiet '" + (out / "result.json").string() + "'");
  EXPECT_EQ(check.exit_code, j["feasible"].get<bool>() ? 0 : 3) << check.out << check.err;
}

TEST(LayoutInterrupt, SecondSignalExitsAtOnceWithoutWriting) {
  const auto out = temp_dir("interrupt2") / "out";
  std::filesystem::remove_all(out);
  const pid_t pid = start_optimize(kTeng, out);
  ASSERT_GT(pid, 0);
  while (cpu_seconds(pid) < 0.5) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  // Back to back, so the second arrives before the finished runs are
  // written (a Teng step takes well under 20 ms); two different signals,
  // since two pending SIGTERMs would merge into one.
  kill(pid, SIGTERM);
  kill(pid, SIGINT);
  EXPECT_EQ(wait_exit_code(pid), 130);
  EXPECT_FALSE(std::filesystem::exists(out / "result.json"));
}
