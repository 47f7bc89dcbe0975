#include "command_support.hpp"

#include "satlayout/core/interrupt.hpp"

#include <fmt/format.h>

namespace satlayout::cli {

void ProgressDisplay::operator()(const api::ProgressEvent& e) {
  if (!enabled_) return;
  if (!line_ || e.stage != stage_) {
    if (line_) line_->finish();
    stage_ = e.stage;
    line_ = std::make_unique<Progress>(e.stage, e.total, true);
  }
  if (e.finished) {
    line_->finish(e.message);
    line_.reset();
  } else {
    line_->update(e.done, e.message);
  }
}

api::RunHooks interruptible_hooks(ProgressDisplay& display) {
  api::RunHooks hooks;
  hooks.progress = [&display](const api::ProgressEvent& e) { display(e); };
  hooks.stop = interrupt_requested;
  return hooks;
}

void validate_request(const std::function<void()>& validate, const FlagNames& flags) {
  try {
    validate();
  } catch (const InputError& e) {
    const auto flag = flags.find(e.where().key);
    if (flag == flags.end()) throw;
    // As a flag reads on the command line: "--com 5: the configuration gives 1 CoM(s), ...".
    throw UsageError(fmt::format("{} {}: {}", flag->second, e.value(), e.rule()));
  }
}

}  // namespace satlayout::cli
