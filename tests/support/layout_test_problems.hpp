#pragma once
// Small layout problems shared by the optimisation and layout tests: each
// solves in well under a second and has a known property to check. Each is
// a layout file: the problem (`.spec`) and its optimizer settings.

#include "satlayout/io/spec_node.hpp"
#include "satlayout/layout/layout_spec_reader.hpp"

#include <string>

#include <fmt/format.h>

namespace satlayout::testing {

// Two equal boxes above a heavy point mass, products objective, far rule:
// the optimum puts them mirror-symmetric on the X or Y axis (f -> 0).
inline layout::LayoutFile two_symmetric_boxes() {
  return layout::read_layout_file(load_spec_text(R"(
domains: [{face: deck, z: 0, side: above, outline: {shape: rectangle, size: [1.2, 0.8]}}]
components:
  - {name: A, shape: box, size: [0.2, 0.2, 0.1], mass: 5, face: deck}
  - {name: B, shape: box, size: [0.2, 0.2, 0.1], mass: 5, face: deck}
fixed_parts:
  - {name: tank, shape: point, mass: 50, position: [0, 0, -0.5]}
constraints:
  far: [{a: A, b: B, distance: 0.5}]
objective: products
optimizer: {iterations: 60, patience: 30}
)", "two.yaml"));
}

// Three parts (free, 90-degree-step and fixed rotation) on a disc with a
// keep-out and a CoM box: every kind of variable, feasible in a few steps.
inline layout::LayoutFile three_mixed_parts() {
  return layout::read_layout_file(load_spec_text(R"(
domains: [{face: f, z: 0, side: above, outline: {shape: circle, radius: 0.4}, keep_outs: [{shape: circle, radius: 0.1}]}]
components:
  - {name: A, shape: box, size: [0.3, 0.1, 0.1], mass: 2, face: f, rotation: free}
  - {name: B, shape: box, size: [0.2, 0.15, 0.1], mass: 3, face: f, rotation: steps90}
  - {name: C, shape: cylinder, radius: 0.08, height: 0.2, mass: 1, face: f}
constraints:
  com: {tolerance: [0.02, 0.02]}
objective: moments
optimizer: {iterations: 40, patience: 20, circle_accuracy: 0.01}
)", "three.yaml"));
}

// Eight cylinders of one size and masses 1, 1 + step, ... 1 + 7 step on a
// disc, moments objective: where each sits is an assignment (heavy ones
// inward), the problem the swap descent solves.
inline layout::LayoutFile eight_equal_cylinders(double step = 1) {
  std::string yaml = "domains: [{face: f, z: 0, side: above, outline: {shape: circle, radius: 0.45}}]\ncomponents:\n";
  for (int k = 0; k < 8; ++k)
    yaml += "  - {name: C" + std::to_string(k + 1) + ", shape: cylinder, radius: 0.09, height: 0.1, mass: " +
            fmt::format("{:.17g}", 1 + k * step) + ", face: f}\n";
  yaml += "constraints:\n  com: {tolerance: [0.02, 0.02]}\nobjective: moments\noptimizer: {circle_accuracy: 0.01}\n";
  return layout::read_layout_file(load_spec_text(yaml, "eight.yaml"));
}

// `count` cylinders of two sizes (radii 0.066 and 0.09 m, areas within half
// of each other) and rising masses 1, 2, ... on a plate, moments objective.
inline layout::LayoutFile cylinders_of_two_sizes(int count, const char* plate_radius, const char* com_tolerance,
                                                 const char* optimizer) {
  std::string yaml = std::string("domains: [{face: f, z: 0, side: above, outline: {shape: circle, radius: ") +
                     plate_radius + "}}]\ncomponents:\n";
  for (int k = 0; k < count; ++k)
    yaml += "  - {name: C" + std::to_string(k + 1) + ", shape: cylinder, radius: " + (k % 2 ? "0.09" : "0.066") +
            ", height: 0.1, mass: " + std::to_string(k + 1) + ", face: f}\n";
  yaml += std::string("constraints:\n  com: {tolerance: [") + com_tolerance + ", " + com_tolerance +
          "]}\nobjective: moments\n" + optimizer;
  return layout::read_layout_file(load_spec_text(yaml, "cylinders.yaml"));
}

// Ten of them on a 0.40 m plate: exchanges the objective wants do not all
// fit, so some of the swap descent's settles fail.
inline layout::LayoutFile ten_cylinders_of_two_sizes() {
  return cylinders_of_two_sizes(10, "0.40", "0.02", "optimizer: {circle_accuracy: 0.01}\n");
}

// Twenty on a 0.46 m plate (fill 0.6): a problem of kManyParts parts,
// where the search settings of larger layouts start (resolve_auto).
inline layout::LayoutFile twenty_cylinders_of_two_sizes() { return cylinders_of_two_sizes(20, "0.46", "0.003", ""); }

}  // namespace satlayout::testing
