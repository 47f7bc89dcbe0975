#pragma once
// The CoM path of the design pipeline (docs/design-pipeline.md, "CoM path
// rule"): the launch point (tanks full, arrays stowed), then `orbit_points`
// points with the arrays deployed at fill 1 .. 0 in equal steps, the last
// the end of life. Each point's mass properties are those of the bus
// design's parts at that fill (bus::parts_at_fill).

#include "satlayout/bus/bus_spec.hpp"
#include "satlayout/design/stage_data.hpp"
#include "satlayout/optimize/bus_design.hpp"

#include <vector>

namespace satlayout::design {

// `design` must not be empty (its best run gives the layout); orbit_points >= 2.
std::vector<CoMPoint> com_path(const bus::BusSpec& spec, const bus::BusDesign& design, int orbit_points);

}  // namespace satlayout::design
