#pragma once
// Tests that interrupt the real CLI (issue 11 item 4): start `satlayout ARGS`
// as a child with stdout/stderr to /dev/null, wait on its processor time
// (so the wait does not depend on how loaded the machine is), signal it and
// collect its exit code.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace satlayout::testing {

inline pid_t start_satlayout(const std::vector<std::string>& args) {
  std::vector<std::string> argv_text{SATLAYOUT_CLI};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execv(SATLAYOUT_CLI, argv.data());
    _exit(127);
  }
  return pid;
}

// utime + stime of the child [s], from /proc; -1 once it has exited.
inline double child_cpu_seconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(in, line)) return -1;
  const auto close = line.rfind(')');
  if (close == std::string::npos) return -1;
  std::istringstream rest(line.substr(close + 2));
  std::string field;
  char state = '?';
  long long utime = 0, stime = 0;
  for (int k = 3; k <= 15 && rest >> field; ++k) {
    if (k == 3) state = field[0];
    if (k == 14) utime = std::stoll(field);
    if (k == 15) stime = std::stoll(field);
  }
  if (state == 'Z' || state == 'X') return -1;
  return static_cast<double>(utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

// Waits until the child has used `seconds` of processor time; false if it
// exited first (the run was too short for the test).
inline bool wait_cpu(pid_t pid, double seconds) {
  for (;;) {
    const double used = child_cpu_seconds(pid);
    if (used < 0) return false;
    if (used >= seconds) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

inline int wait_exit_code(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// A first and a second signal at once: SIGINT then SIGTERM (two different
// signals, so the kernel cannot merge them into one pending signal).
inline void signal_twice(pid_t pid) {
  kill(pid, SIGINT);
  kill(pid, SIGTERM);
}

}  // namespace satlayout::testing
