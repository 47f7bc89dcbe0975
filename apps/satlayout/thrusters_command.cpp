#include "thrusters_command.hpp"

#include "satlayout/api/thrusters_allocate.hpp"
#include "satlayout/api/thrusters_analyze.hpp"
#include "satlayout/core/enum_names.hpp"
#include "satlayout/io/atomic_file.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <vector>

namespace satlayout::cli {
namespace {

// "TX,TY,TZ" in N*m: exactly three finite plain numbers (their bound is the
// request's rule).
Eigen::Vector3d parse_torque(const std::string& text) {
  std::vector<std::string> items;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    items.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (items.size() != 3) throw UsageError(fmt::format("--torque '{}': give three numbers TX,TY,TZ in N*m", text));
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) {
    const std::string& item = items[static_cast<std::size_t>(k)];
    char* end = nullptr;
    v[k] = std::strtod(item.c_str(), &end);
    while (*end == ' ') ++end;
    if (end == item.c_str() || *end != '\0' || !std::isfinite(v[k]))
      throw UsageError(fmt::format("--torque '{}': '{}' is not a finite number (N*m)", text, item));
  }
  return v;
}

}  // namespace

int run_thrusters_analyze(const ThrustersAnalyzeOptions& options) {
  const auto result = api::run_thruster_analysis(api::read_thruster_analysis_request(options.config_file));
  const bool table = options.format == "table";
  // Rendered (and guarded) before anything is written.
  const std::string text = table ? api::thruster_analysis_table_text(result) : api::thruster_analysis_json_text(result);
  const bool to_stdout = options.out.empty() || options.out == "-";
  const api::ThrusterAnalysisFiles files{to_stdout ? "" : options.out, table, options.svgs};
  validate_request([&] { api::check_thruster_analysis_files(result, files); }, {{"svg", "--svg"}});
  api::write_thruster_analysis_files(result, files);
  if (to_stdout) write_output(options.out, text);
  return kExitOk;
}

int run_thrusters_allocate(const ThrustersAllocateOptions& options) {
  api::ThrusterAllocationRequest req;
  req.torque = parse_torque(options.torque);
  req.method = parse_enum<thrusters::AllocationMethod>(options.method);
  req.policy = parse_enum<thrusters::MinOnTimePolicy>(options.policy);
  req.lp_solver = options.lp_solver == "clp" ? thrusters::LpSolver::clp : thrusters::LpSolver::fast;
  req.com_index = options.com_index;
  req.config = thrusters::read_thruster_config_file(options.config_file);
  req.source = options.config_file;
  validate_request([&] { req.validate(); }, {{"torque", "--torque"}, {"com_index", "--com"}});
  write_output(options.out, api::thruster_allocation_json_text(api::run_thruster_allocation(req)));
  return kExitOk;
}

}  // namespace satlayout::cli
