#pragma once
// Interruption of long commands (SIGINT, SIGTERM). While an InterruptGuard
// lives, the first signal only sets a flag that the command polls at its
// safe points (between annealing steps, between runs, ...): it then stops,
// writes what it has finished marked "interrupted": true, and exits with
// kExitInterrupted. A second signal exits at once with kExitInterrupted,
// writing nothing (files are written atomically, so none is half-written).
//
//   InterruptGuard guard;                 // handlers installed
//   while (work_left() && !interrupt_requested()) step();
//   ...                                   // old handlers back at scope end

namespace satlayout {

inline constexpr int kExitInterrupted = 130;  // 128 + SIGINT, as shells report it

class InterruptGuard {
 public:
  InterruptGuard();   // installs the handlers, clears the flag
  ~InterruptGuard();  // restores the previous handlers
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
};

// True once a signal arrived while a guard was installed (async-signal-safe flag).
bool interrupt_requested();
// The signal number that set it (0 if none).
int interrupt_signal();
// Sets the flag as a signal would (for callers with their own stop
// conditions, and for tests).
void request_interrupt();

}  // namespace satlayout
