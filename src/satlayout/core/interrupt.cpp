#include "satlayout/core/interrupt.hpp"

#include <unistd.h>

#include <csignal>

namespace satlayout {
namespace {

volatile std::sig_atomic_t g_signal = 0;
struct sigaction g_old_int, g_old_term;

extern "C" void on_signal(int sig) {
  // A second signal: leave now, without running destructors or writing.
  if (g_signal != 0) ::_exit(kExitInterrupted);
  g_signal = sig;
}

}  // namespace

InterruptGuard::InterruptGuard() {
  g_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGTERM, &sa, &g_old_term);
}

InterruptGuard::~InterruptGuard() {
  // After a first signal the program is on its way out with 130: a second
  // signal arriving after the guard must still exit 130 at once, not take
  // the default action (which would report death by signal).
  if (g_signal != 0) return;
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
}

bool interrupt_requested() { return g_signal != 0; }
int interrupt_signal() { return static_cast<int>(g_signal); }
void request_interrupt() { g_signal = SIGINT; }

}  // namespace satlayout
