#include "satlayout/api/run_hooks.hpp"

#include <filesystem>

namespace satlayout::api {

void RunHooks::report(const std::string& stage, std::size_t done, std::size_t total, const std::string& message) const {
  if (progress) progress(ProgressEvent{stage, done, total, message, false});
}

void RunHooks::finish(const std::string& stage, const std::string& message) const {
  if (progress) progress(ProgressEvent{stage, 0, 0, message, true});
}

std::string file_stage(const std::string& what, const std::string& file) {
  const std::string name = std::filesystem::path(file).filename().string();
  return name.empty() ? what : what + " " + name;
}

RunHooks nested_hooks(const RunHooks& outer, const std::string& stage, const std::string& prefix) {
  RunHooks inner;
  inner.stop = outer.stop;
  if (outer.progress)
    inner.progress = [progress = outer.progress, stage, prefix](const ProgressEvent& e) {
      if (e.finished) return;
      progress(ProgressEvent{stage, e.done, e.total, prefix + e.message, false});
    };
  return inner;
}

}  // namespace satlayout::api
