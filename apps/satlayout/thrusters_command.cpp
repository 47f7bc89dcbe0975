#include "thrusters_command.hpp"

#include "satlayout/core/error.hpp"
#include "satlayout/core/physical_limits.hpp"
#include "satlayout/io/atomic_file.hpp"
#include "satlayout/io/json_output.hpp"
#include "satlayout/io/output_set.hpp"
#include "satlayout/report/thruster_svg.hpp"
#include "satlayout/thrusters/allocation.hpp"
#include "satlayout/thrusters/firing.hpp"
#include "satlayout/thrusters/thruster_analysis.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"
#include "satlayout/report/thruster_report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <vector>

namespace satlayout::cli {
namespace {

// "TX,TY,TZ" in N*m: exactly three finite plain numbers.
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
    if (!(std::abs(v[k]) <= kMaxTorque))
      throw UsageError(fmt::format("--torque '{}': '{}' must not exceed {:g} N*m in magnitude (the physical bound)",
                                   text, item, kMaxTorque));
  }
  return v;
}

}  // namespace

int run_thrusters_analyze(const ThrustersAnalyzeOptions& options) {
  const auto config = thrusters::read_thruster_config_file(options.config_file);
  const auto analyses = thrusters::analyze(config);
  auto j = thrusters::analysis_to_json(config, analyses);
  j["config_file"] = options.config_file;
  // The table shows the same numbers: the guard runs for both formats.
  require_finite_json(j, "the thruster analysis");
  const std::string text = options.format == "table" ? thrusters::analysis_table(config, analyses) : j.dump(2) + "\n";
  // Both files are staged before either is renamed, the report last: a
  // report never stands beside a missing or stale picture.
  StagedFiles files;
  if (!options.svg.empty()) files.stage(options.svg, thruster_config_svg(config, analyses.front()));
  const bool to_stdout = options.out.empty() || options.out == "-";
  if (!to_stdout) files.stage(options.out, text);
  files.commit();
  if (to_stdout) write_output(options.out, text);
  return 0;
}

int run_thrusters_allocate(const ThrustersAllocateOptions& options) {
  const Eigen::Vector3d demand = parse_torque(options.torque);
  const auto method = parse_enum<thrusters::AllocationMethod>(options.method);
  const auto policy = parse_enum<thrusters::MinOnTimePolicy>(options.policy);
  const auto config = thrusters::read_thruster_config_file(options.config_file);
  if (options.com_index < 0 || options.com_index >= static_cast<int>(config.com_B.size()))
    throw UsageError(fmt::format("--com {}: the file gives {} CoM(s), indices 0..{}", options.com_index,
                                 config.com_B.size(), config.com_B.size() - 1));
  const Eigen::Vector3d com = config.com_B[static_cast<std::size_t>(options.com_index)];
  thrusters::AllocatorOptions ao;
  ao.lp_solver = options.lp_solver == "clp" ? thrusters::LpSolver::clp : thrusters::LpSolver::fast;
  const auto allocator =
      thrusters::make_allocator(method, thrusters::torque_matrix(config, com), thrusters::max_thrusts(config), ao);
  thrusters::Firing firing(config, com, policy);
  thrusters::FiredDemand result;
  thrusters::allocate_and_fire(*allocator, firing, demand, result);
  auto j = thrusters::allocation_to_json(config, method, com, demand, policy, result);
  j["config_file"] = options.config_file;
  write_output(options.out, dump_checked_json(j, "the allocation"));
  return 0;
}

}  // namespace satlayout::cli
