#pragma once
// Progress for long runs: a single self-rewriting line on a terminal, nothing
// when stderr is piped or when the user asked for --quiet.

#include <chrono>
#include <cstddef>
#include <string>

namespace satlayout {

class Progress {
 public:
  // total == 0 means unknown. enabled is usually progress_wanted(quiet).
  Progress(std::string label, std::size_t total, bool enabled);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Reports that `done` of total steps are finished, with an optional note
  // ("best f = 111.7"). Redraws at most ten times a second.
  void update(std::size_t done, const std::string& note = {});
  void finish(const std::string& note = {});

 private:
  void draw(std::size_t done, const std::string& note);
  std::string label_;
  std::size_t total_;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

// True when stderr is a terminal and quiet is false.
bool progress_wanted(bool quiet);

}  // namespace satlayout
