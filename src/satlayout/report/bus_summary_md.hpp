#pragma once
// summary.md of `satlayout layout design`: the configuration numbers with
// their rules, mass budget, modal estimate, floor assignment, positions, mass
// properties (nominal and launch), near and far distances, stability and the
// runs. When the bus file names study L (`reference: study_l`) these are the
// analogues of its Tables 8, 10, 11, 12, 13-14, 15 and 9, each beside the
// published value; for any other satellite no study value is printed.

#include "satlayout/bus/bus_spec.hpp"
#include "satlayout/optimize/bus_design.hpp"

#include <string>

namespace satlayout::bus {

std::string bus_summary_markdown(const BusSpec& spec, const BusDesign& design);

}  // namespace satlayout::bus
