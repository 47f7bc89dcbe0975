#pragma once
// The two hooks every long library call takes (docs/architecture.md, "The
// API"): a progress callback and a stop predicate. The library never prints
// and never reads a signal itself: the CLI draws the progress line from the
// events (core/progress) and passes `interrupt_requested` as the stop.
//
//   api::RunHooks hooks;
//   hooks.progress = [](const api::ProgressEvent& e) { std::printf("%s %zu/%zu\n", e.stage.c_str(), e.done, e.total); };
//   hooks.stop = [] { return time_is_up(); };       // polled at safe points
//
// Both are optional. `progress` may be called from worker threads, but one
// call at a time; `stop` may be called from several threads at once.

#include <cstddef>
#include <functional>
#include <string>

namespace satlayout::api {

struct ProgressEvent {
  std::string stage;      //!< what runs, e.g. "layout teng-2010.yaml", "stage 2/4 thrusters"
  std::size_t done = 0;   //!< steps finished
  std::size_t total = 0;  //!< steps in all (0: unknown)
  std::string message;    //!< e.g. "run 2/10, merit 1.25"; on the last event, the outcome
  bool finished = false;  //!< the last event of this stage
};

struct RunHooks {
  std::function<void(const ProgressEvent&)> progress;
  // True asks the call to stop at its next safe point and return what it
  // has finished (each result says how it marks that).
  std::function<bool()> stop;

  bool stop_requested() const { return stop && stop(); }
  void report(const std::string& stage, std::size_t done, std::size_t total, const std::string& message = {}) const;
  void finish(const std::string& stage, const std::string& message = {}) const;
};

// The progress stage of a call on a file: "layout teng-2010.yaml" (the
// file's name), or "layout" when it has none.
std::string file_stage(const std::string& what, const std::string& file);

// Hooks for one part of a longer run (a pipeline stage calling a
// capability): its events go to `outer` under `stage`, its messages after
// `prefix`; its `finished` events are dropped (the outer run finishes its
// own stage). The stop is the outer one.
RunHooks nested_hooks(const RunHooks& outer, const std::string& stage, const std::string& prefix = {});

}  // namespace satlayout::api
