#pragma once
// The result of `satlayout layout optimize` as JSON. It holds the whole
// problem in the input form (domains, components with their poses, fixed
// parts, `requirements` = the constraint definitions, `objective_terms`,
// `optimizer`) so that read_layout_spec(..., SpecForm::result) rebuilds it
// and `layout check` re-verifies it from the file alone; and the outcome:
// `objective` [kg*m^2], `feasible`, `constraints` [{name, value, limit,
// sense, unit, margin, satisfied}], `mass_properties`, runs and statistics
// (no times: those go to timing.json, so the file is the same for a seed).

#include "satlayout/optimize/layout_algorithm_settings.hpp"
#include "satlayout/optimize/layout_optimizer.hpp"
#include "satlayout/layout/layout_spec.hpp"
#include "satlayout/layout/layout_verifier.hpp"

#include <nlohmann/json.hpp>

#include <vector>

namespace satlayout::layout {

inline constexpr const char* kLayoutResultFormat = "satlayout-layout-result-1";

nlohmann::json footprint_json(const Footprint& f);
nlohmann::json constraint_json(const ConstraintCheck& c);

// The `optimizer` block: the problem's two entries (circle_accuracy,
// tolerance) and the settings the runs used.
nlohmann::json optimizer_json(const LayoutSpec& spec, const LayoutAlgorithmSettings& settings);

// The problem with every component at `pose`, in the input form (no
// `optimizer` block: what a layout is judged by).
nlohmann::json layout_problem_json(const LayoutSpec& spec, const Pose& pose);
// That and the `optimizer` block of the settings the runs used.
nlohmann::json layout_spec_json(const LayoutSpec& spec, const LayoutAlgorithmSettings& settings, const Pose& pose);

// layout_spec_json + the verification; runs/statistics when given.
nlohmann::json layout_result_json(const LayoutSpec& spec, const LayoutAlgorithmSettings& settings, const Pose& pose,
                                  const VerificationReport& report, const std::vector<LayoutRun>* runs = nullptr,
                                  const RunStatistics* statistics = nullptr);


}  // namespace satlayout::layout
