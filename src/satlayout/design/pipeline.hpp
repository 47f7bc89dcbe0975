#pragma once
// The design pipeline (issue 12, docs/design-pipeline.md): bus configuration
// and layout with the mass properties along the CoM path -> thruster
// configuration optimised (`fuel`) about every CoM of the path -> capability
// analysis at both ends -> closed-loop simulation at both ends -> the report
// (report.html, design.json, timing.json). Each stage is the library call of
// its sub-command (api/): its folder holds that command's files for the
// stage's input file, the input itself and stage.json; the recorded command
// re-runs it alone with the same result. A stage is reused when its key has
// not changed (stage_cache.hpp).
//
//   const design::Mission m = design::read_mission_file("examples/geo-comsat.yaml");
//   design::DesignOptions o;
//   o.out_dir = "out/example";
//   const design::DesignOutcome r = design::run_design(m, o, hooks);   // hooks.stop: keep the finished stages
//   r.failed;                                                          // requirements not met

#include "satlayout/api/run_hooks.hpp"
#include "satlayout/design/mission.hpp"
#include "satlayout/design/requirements.hpp"

#include <cstdint>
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
  std::string tool_version;           //!< part of every stage key
};

struct StageRun {
  std::string name;
  std::string key;
  bool reused = false;
  std::string input;    //!< relative to the out folder
  std::string command;  //!< re-runs the stage alone, from the out folder
  double wall_seconds = 0;
  std::string cache_note;  //!< why a stage.json with this key was not reused (damaged); empty otherwise
};

struct DesignOutcome {
  std::vector<StageRun> stages;
  std::vector<Requirement> requirements;
  std::string report_file;  //!< empty when interrupted
  std::string design_file;
  int failed = 0;  //!< requirements not met (not judged when interrupted)
  // hooks.stop ended the design (polled before each stage and inside at the
  // capabilities' safe points): finished stages are kept, the stage under way
  // is dropped, design.json is written marked "interrupted", no report.html.
  bool interrupted = false;
};

// Throws StageError for a stage that cannot run, InputError for a bad
// mission, OutputPathError for an out folder that cannot be used or that
// another run holds (io/output_folder).
DesignOutcome run_design(const Mission& mission, const DesignOptions& options, const api::RunHooks& hooks = {});

}  // namespace satlayout::design
