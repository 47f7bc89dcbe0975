#pragma once
// What every command shares: the progress line drawn from the library's
// hooks (core/progress), request validation with the fields the command
// line set named as its flags, and the exit codes.

#include "satlayout/api/run_hooks.hpp"
#include "satlayout/core/error.hpp"
#include "satlayout/core/progress.hpp"

#include <functional>
#include <map>
#include <memory>
#include <string>

namespace satlayout::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInfeasible = 3;  // a layout or design that is not feasible, a requirement not met

// One progress line per stage of the events (on a terminal, unless quiet).
class ProgressDisplay {
 public:
  explicit ProgressDisplay(bool quiet) : enabled_(progress_wanted(quiet)) {}
  void operator()(const api::ProgressEvent& e);

 private:
  bool enabled_;
  std::string stage_;
  std::unique_ptr<Progress> line_;
};

// Hooks that draw on `display` and stop on SIGINT/SIGTERM (an
// InterruptGuard must live while they are used: core/interrupt.hpp).
api::RunHooks interruptible_hooks(ProgressDisplay& display);

// request.validate(); an InputError at a field the command line set
// (`flags`: field -> flag) is re-thrown as a UsageError naming the flag.
using FlagNames = std::map<std::string, std::string>;
void validate_request(const std::function<void()>& validate, const FlagNames& flags);

}  // namespace satlayout::cli
