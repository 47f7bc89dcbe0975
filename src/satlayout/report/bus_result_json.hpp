#pragma once
// result.json of `satlayout layout design`: the detail-layout result of all
// floors in the form `layout optimize` writes (report/layout_result_json,
// floors as faces, so `layout check` verifies it unchanged) plus a `design`
// section: the input it was made from, configuration numbers with their rules, mass budget, modal
// estimate, primary layout (both methods), attempts, runs, the two
// conditions and the stability table. No timings: they go to timing.json
// (bus_timing_json), so a seed gives a byte-identical result.json.

#include "satlayout/bus/bus_spec.hpp"
#include "satlayout/optimize/bus_design.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace satlayout::bus {

// -2: the section carries its input (`input`, the bus file's text as lines).
inline constexpr const char* kBusDesignFormat = "satlayout-bus-design-2";

// The sections of `design`, each from the quantities that define it (also
// what `layout check` compares a result's claims with).
nlohmann::json configuration_json(const BusConfiguration& config);
nlohmann::json mass_budget_json(const MassBudget& budget);
nlohmann::json modal_estimate_json(const Conditions& conditions);
// Study L's published value beside each stability term only for its satellite.
nlohmann::json conditions_json(const Conditions& conditions, bool with_study_l);
nlohmann::json assignment_json(const AssignmentProblem& problem, const Assignment& assignment);

// The input text as the section stores it: a list of its lines, each with
// its line end, a line longer than a YAML value may be (4096 bytes) cut
// into pieces at character boundaries; the pieces joined are the text.
nlohmann::json input_json(const std::string& text);
// The text of input_json's list; nullopt when `j` is not a list of strings.
std::optional<std::string> input_text(const nlohmann::json& j);

nlohmann::json bus_design_json(const BusSpec& spec, const BusDesign& design);
nlohmann::json bus_result_json(const BusSpec& spec, const BusDesign& design);
nlohmann::json bus_timing_json(const BusDesign& design);

}  // namespace satlayout::bus
