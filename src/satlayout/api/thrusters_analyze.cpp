#include "satlayout/api/thrusters_analyze.hpp"

#include "satlayout/core/validation.hpp"
#include "satlayout/io/json_output.hpp"
#include "satlayout/io/output_set.hpp"
#include "satlayout/report/thruster_report.hpp"
#include "satlayout/report/thruster_svg.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

#include <fmt/format.h>

namespace satlayout::api {
namespace {

nlohmann::json analysis_json(const ThrusterAnalysisResult& r) {
  auto j = thrusters::analysis_to_json(r.config, r.analyses);
  j["config_file"] = r.source;
  return j;
}

}  // namespace

void ThrusterAnalysisRequest::validate() const { thrusters::validate(config); }

ThrusterAnalysisRequest read_thruster_analysis_request(const std::string& config_file) {
  return {thrusters::read_thruster_config_file(config_file), config_file};
}

ThrusterAnalysisResult run_thruster_analysis(const ThrusterAnalysisRequest& request, const RunHooks&) {
  request.validate();
  return {request.config, thrusters::analyze(request.config), request.source};
}

std::string thruster_analysis_json_text(const ThrusterAnalysisResult& result) {
  return dump_checked_json(analysis_json(result), "the thruster analysis");
}

std::string thruster_analysis_table_text(const ThrusterAnalysisResult& result) {
  // The table shows the same numbers: the guard runs for both formats.
  require_finite_json(analysis_json(result), "the thruster analysis");
  return thrusters::analysis_table(result.config, result.analyses);
}

void check_thruster_analysis_files(const ThrusterAnalysisResult& result, const ThrusterAnalysisFiles& files) {
  if (files.svgs.size() > result.analyses.size())
    invalid_field("svg", fmt::format("{} pictures", files.svgs.size()),
                  fmt::format("one picture per CoM: the configuration gives {}", result.analyses.size()));
}

std::vector<std::pair<std::string, std::string>> thruster_analysis_files(const ThrusterAnalysisResult& result,
                                                                         const ThrusterAnalysisFiles& files) {
  check_thruster_analysis_files(result, files);
  std::vector<std::pair<std::string, std::string>> out;
  for (std::size_t k = 0; k < files.svgs.size(); ++k)
    out.emplace_back(files.svgs[k], thruster_config_svg(result.config, result.analyses[k]));
  if (!files.report.empty())
    out.emplace_back(files.report,
                     files.table ? thruster_analysis_table_text(result) : thruster_analysis_json_text(result));
  return out;
}

void write_thruster_analysis_files(const ThrusterAnalysisResult& result, const ThrusterAnalysisFiles& files) {
  // Staged before any is renamed, the report last: a report never stands
  // beside a missing or stale picture.
  StagedFiles staged;
  for (const auto& [path, text] : thruster_analysis_files(result, files)) staged.stage(path, text);
  staged.commit();
}

}  // namespace satlayout::api
