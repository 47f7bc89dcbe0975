#pragma once
// Analysis of a thruster configuration about each of its CoMs (torque
// matrix, e_min, impulse bits, positive spanning, capability, single
// failures): what `satlayout thrusters analyze` computes and writes.
//
//   auto req = api::read_thruster_analysis_request("examples/thrusters/geo-12.yaml");
//   const api::ThrusterAnalysisResult r = api::run_thruster_analysis(req);
//   r.analyses[0].capability.capability_radius;           // [N*m], about the nominal CoM
//   api::write_thruster_analysis_files(r, {"analysis.json", false, {"launch.svg"}});

#include "satlayout/api/run_hooks.hpp"
#include "satlayout/thrusters/thruster_analysis.hpp"
#include "satlayout/thrusters/thruster_config.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace satlayout::api {

struct ThrusterAnalysisRequest {
  thrusters::ThrusterConfig config;  //!< analysed about every CoM of config.com_B, nominal (first) first
  std::string source;                //!< the configuration's file, written as "config_file"; may be empty
  void validate() const;             //!< thrusters::validate (InputError naming field, value, rule)
};

ThrusterAnalysisRequest read_thruster_analysis_request(const std::string& config_file);

struct ThrusterAnalysisResult {
  thrusters::ThrusterConfig config;
  std::vector<thrusters::ComAnalysis> analyses;  //!< one per CoM of config.com_B, in order
  std::string source;
};

ThrusterAnalysisResult run_thruster_analysis(const ThrusterAnalysisRequest& request, const RunHooks& hooks = {});

// The report (`--format json`, the default, or `table`); both refuse a non-finite number.
std::string thruster_analysis_json_text(const ThrusterAnalysisResult& result);
std::string thruster_analysis_table_text(const ThrusterAnalysisResult& result);

// Where `thrusters analyze` writes: the report to `report` (empty: none,
// the CLI prints it), and picture k (three views, plumes, capability) about
// CoM k to svgs[k] (`--svg`, once per CoM wanted, nominal first).
struct ThrusterAnalysisFiles {
  std::string report;
  bool table = false;
  std::vector<std::string> svgs;
};

// InputError (key "svg") when more pictures are asked for than the
// configuration has CoMs.
void check_thruster_analysis_files(const ThrusterAnalysisResult& result, const ThrusterAnalysisFiles& files);
// (path, contents) of every file, pictures first, the report last (checked first).
std::vector<std::pair<std::string, std::string>> thruster_analysis_files(const ThrusterAnalysisResult& result,
                                                                         const ThrusterAnalysisFiles& files);
// Writes them as one staged set (io/output_set StagedFiles: none is renamed
// unless all were staged; the report last).
void write_thruster_analysis_files(const ThrusterAnalysisResult& result, const ThrusterAnalysisFiles& files);

}  // namespace satlayout::api
