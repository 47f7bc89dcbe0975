#include "command_support.hpp"

#include "satlayout/core/interrupt.hpp"

#include <fmt/format.h>

#include <algorithm>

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
    const auto& issues = e.issues();
    if (std::none_of(issues.begin(), issues.end(), [&](const InputIssue& i) { return flags.count(i.where.key) > 0; }))
      throw;
    // Every broken rule, one a line; those of a flag as it reads on the
    // command line: "--com 5: the configuration gives 1 CoM(s), ...".
    std::string text;
    for (const auto& i : issues) {
      const auto flag = flags.find(i.where.key);
      text += (text.empty() ? "" : "\n") + (flag == flags.end() ? format_input_error(i)
                                                                : fmt::format("{} {}: {}", flag->second, i.value, i.rule));
    }
    throw UsageError(text);
  }
}

}  // namespace satlayout::cli
