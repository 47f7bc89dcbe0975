#include "satlayout/api/thrusters_compare.hpp"

#include "satlayout/core/validation.hpp"
#include "satlayout/io/json_output.hpp"
#include "satlayout/optimize/thruster_study.hpp"
#include "satlayout/report/thruster_design_svg.hpp"
#include "satlayout/thruster_design/design_evaluation.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>

namespace satlayout::api {

namespace td = thruster_design;

namespace {

// The design spec a configuration of `count` thrusters is judged on: the
// spec itself, or its face rule replicated for that count (as a study does).
td::DesignSpec spec_for(const td::DesignSpec& spec, std::size_t k, int count) {
  try {
    return optimize::spec_for_count(spec, count);
  } catch (const std::invalid_argument& e) {
    invalid_field(fmt::format("configs[{}].config.thrusters", k), fmt::format("{} thrusters", count), e.what());
  }
}

}  // namespace

void ThrusterCompareRequest::validate() const {
  Violations v;
  v.absorb([&] { td::validate(spec); });
  const bool spec_ok = v.empty();
  v.require_at_least("configs", static_cast<long long>(configs.size()), 2);
  for (std::size_t k = 0; k < configs.size(); ++k) {
    v.absorb([&] { thrusters::validate(configs[k].config); });
    if (configs[k].label.empty()) v.add(fmt::format("configs[{}].label", k), "", "must not be empty");
    if (spec_ok) v.absorb([&] { (void)spec_for(spec, k, static_cast<int>(configs[k].config.thrusters.size())); });
  }
  v.throw_if_any();
}

std::string compare_label(const thrusters::ThrusterConfig& config, const std::string& file) {
  return config.name.empty() ? std::filesystem::path(file).stem().string() : config.name;
}

OnTimeComparison on_time_comparison(std::vector<std::string> labels,
                                    const std::vector<const thrusters::ThrusterConfig*>& configs,
                                    std::vector<td::DesignEvaluation> evaluations) {
  OnTimeComparison c;
  c.labels = std::move(labels);
  for (const auto* config : configs) {
    std::vector<std::string> names;
    for (const auto& t : config->thrusters) names.push_back(t.name);
    c.thrusters.push_back(std::move(names));
  }
  c.evaluations = std::move(evaluations);
  return c;
}

ThrusterCompareResult run_thruster_compare(const ThrusterCompareRequest& request, const RunHooks&) {
  request.validate();
  std::vector<std::string> labels;
  std::vector<thrusters::ThrusterConfig> configs;
  std::vector<td::DesignEvaluation> evaluations;
  for (std::size_t k = 0; k < request.configs.size(); ++k) {
    const auto& c = request.configs[k];
    const td::DesignSpec spec = spec_for(request.spec, k, static_cast<int>(c.config.thrusters.size()));
    labels.push_back(c.label);
    configs.push_back(td::in_design_context(spec, c.config));
    evaluations.push_back(td::evaluate_design(spec, configs.back(), true));
  }
  std::vector<const thrusters::ThrusterConfig*> pointers;
  for (const auto& c : configs) pointers.push_back(&c);
  return {request.spec, on_time_comparison(std::move(labels), pointers, std::move(evaluations))};
}

std::vector<std::pair<std::string, std::string>> thruster_compare_files(const ThrusterCompareResult& result) {
  return {{"fig5-on-time.svg", on_time_comparison_svg(result.comparison)},
          {"compare.json",
           dump_checked_json(on_time_comparison_json(result.spec, result.comparison), "the on-time comparison")}};
}

void write_thruster_compare_files(const ThrusterCompareResult& result, OutputSet& out) {
  for (const auto& [name, text] : thruster_compare_files(result)) out.add(name, text);
}

}  // namespace satlayout::api
