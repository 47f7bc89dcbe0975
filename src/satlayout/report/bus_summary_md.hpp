#pragma once
// summary.md of `satlayout layout design`: the configuration numbers with
// their rules, mass budget, modal estimate, and the analogues of study L's
// Tables 8 (floor assignment), 10 (positions), 11 and 12 (mass properties,
// nominal and launch), 13 and 14 (near and far distances) and 15 (stability),
// each beside study L's published value where SPEC §3.5 gives one.

#include "satlayout/bus/bus_spec.hpp"
#include "satlayout/optimize/bus_design.hpp"

#include <string>

namespace satlayout::bus {

std::string bus_summary_markdown(const BusSpec& spec, const BusDesign& design);

}  // namespace satlayout::bus
