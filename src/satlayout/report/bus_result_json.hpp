#pragma once
// result.json of `satlayout layout design`: the detail-layout result of all
// floors in the form `layout optimize` writes (report/layout_result_json,
// floors as faces, so `layout check` verifies it unchanged) plus a `design`
// section: configuration numbers with their rules, mass budget, modal
// estimate, primary layout (both methods), attempts, runs, the two
// conditions and the stability table. No timings: they go to timing.json
// (bus_timing_json), so a seed gives a byte-identical result.json.

#include "satlayout/bus/bus_spec.hpp"
#include "satlayout/optimize/bus_design.hpp"

#include <nlohmann/json.hpp>

namespace satlayout::bus {

inline constexpr const char* kBusDesignFormat = "satlayout-bus-design-1";

nlohmann::json bus_design_json(const BusSpec& spec, const BusDesign& design);
nlohmann::json bus_result_json(const BusSpec& spec, const BusDesign& design);
nlohmann::json bus_timing_json(const BusDesign& design);

}  // namespace satlayout::bus
