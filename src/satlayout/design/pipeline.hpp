#pragma once
// The design pipeline (issue 12, docs/design-pipeline.md): bus configuration
// and layout with the mass properties along the CoM path -> thruster
// configuration optimised (`fuel`) about every CoM of the path -> capability
// analysis at both ends -> closed-loop simulation at both ends -> the report
// (report.html, design.json, timing.json). Each stage writes the input file
// that re-runs it alone with its sub-command, and is reused when its key has
// not changed (stage_cache.hpp).

#include "satlayout/design/mission.hpp"

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace satlayout::design {

// A stage that could not run: names the stage and the file.
class StageError : public std::runtime_error {
 public:
  StageError(std::string stage, std::string file, const std::string& what);
  const std::string& stage() const { return stage_; }
  const std::string& file() const { return file_; }

 private:
  std::string stage_, file_;
};

struct DesignOptions {
  std::string out_dir = "out/design";
  std::optional<std::uint64_t> seed;  //!< overrides the mission's
  bool quiet = false;
  std::string tool_version;           //!< part of every stage key
  // Polled at safe points (before each stage; inside: between annealing
  // steps, generations, control periods). True ends the design: finished
  // stages are kept, the stage under way is dropped, design.json is written
  // marked "interrupted" (DesignOutcome::interrupted), without report.html.
  std::function<bool()> stop;
};

struct StageRun {
  std::string name;
  std::string key;
  bool reused = false;
  std::string input;    //!< relative to the out folder
  std::string command;  //!< re-runs the stage alone
  double wall_seconds = 0;
};

struct Requirement {
  std::string stage, name;
  double value = 0, limit = 0, margin = 0;  //!< margin > 0 (or = 0 for >=/<=) holds
  std::string relation, unit;
  bool satisfied = false;
  //! Beside a value of the fired pulses (a thruster demand's error), the
  //! commanded one it came from; shown, never judged. NaN: none.
  double commanded = std::numeric_limits<double>::quiet_NaN();
};

struct DesignOutcome {
  std::vector<StageRun> stages;
  std::vector<Requirement> requirements;
  std::string report_file;  //!< empty when interrupted
  std::string design_file;
  int failed = 0;  //!< requirements not met (not judged when interrupted)
  bool interrupted = false;
};

DesignOutcome run_design(const Mission& mission, const DesignOptions& options);

}  // namespace satlayout::design
