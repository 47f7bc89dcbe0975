#pragma once
// Shared by the API tests: example paths, a folder to run docs/api.md's
// examples in, the fields an InputError names, and hooks that stop at a
// given progress message.
#include <gtest/gtest.h>

#include "satlayout/api/run_hooks.hpp"
#include "satlayout/core/error.hpp"

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

namespace satlayout::testing {

inline std::string example(const std::string& relative) {
  return std::string(SATLAYOUT_SOURCE_DIR) + "/examples/" + relative;
}

// Makes a fresh folder holding a link to the repository's examples/ the
// current folder, so that code written for the repository's top folder
// ("examples/...", "out/...") runs unchanged and writes nowhere else.
inline void enter_examples_folder(const std::string& tag) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("satlayout-test-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::create_directory_symlink(fs::path(SATLAYOUT_SOURCE_DIR) / "examples", dir / "examples");
  fs::current_path(dir);
}

// The key an InputError thrown by f names ("" when f does not throw one).
inline std::string rejected_field(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.where().key;
  }
  return "";
}

// Every key an InputError thrown by f names, in order (validate() reports
// every broken rule at once).
inline std::vector<std::string> rejected_fields(const std::function<void()>& f) {
  std::vector<std::string> keys;
  try {
    f();
  } catch (const InputError& e) {
    for (const auto& i : e.issues()) keys.push_back(i.where.key);
  }
  return keys;
}

// Hooks whose stop turns true (and stays true) once a progress message
// contains `fragment`, e.g. "run 2/3": a stop during that run.
inline api::RunHooks stop_at_message(const std::string& fragment) {
  auto seen = std::make_shared<bool>(false);
  api::RunHooks h;
  h.progress = [seen, fragment](const api::ProgressEvent& e) {
    *seen = *seen || e.message.find(fragment) != std::string::npos;
  };
  h.stop = [seen] { return *seen; };
  return h;
}

// Hooks whose stop turns true once `events` progress events have arrived
// (and stays true); `seen` counts them.
struct StopAfter {
  explicit StopAfter(std::size_t events) : limit(events) {}
  std::size_t limit;
  std::shared_ptr<std::size_t> seen = std::make_shared<std::size_t>(0);
  api::RunHooks hooks() const {
    api::RunHooks h;
    h.progress = [seen = seen](const api::ProgressEvent& e) {
      if (!e.finished) ++*seen;
    };
    h.stop = [seen = seen, limit = limit] { return *seen >= limit; };
    return h;
  }
};

}  // namespace satlayout::testing
