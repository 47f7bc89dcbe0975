#pragma once
// Reading a layout input file (docs/layout.md describes the format) into a
// LayoutSpec. The result JSON written by `satlayout layout optimize` is read
// by the same code (JSON is YAML), so `layout check` rebuilds the problem
// from the result alone: there the constraint definitions sit under
// `requirements` and the objective weights under `objective_terms`.

#include "satlayout/io/spec_node.hpp"
#include "satlayout/layout/layout_spec.hpp"
#include "satlayout/layout/optimizer_settings.hpp"

#include <optional>
#include <string>
#include <string_view>

namespace satlayout::layout {

enum class SpecForm { input, result };

// The field definitions (io/spec_fields.hpp) of a layout input and of a
// layout result (what `layout check` reads of it).
const MapDef& layout_file_fields();
const MapDef& layout_result_fields();
// A centre-distance rule {a, b, distance} (the bus design's too).
const MapDef& pair_rule_fields();

// A layout file: the problem, and the settings of the algorithm that solves
// it (the `optimizer:` block but its circle_accuracy and tolerance, which
// are the problem's). Both checked by their validate() at the source.
struct LayoutFile {
  LayoutSpec spec;
  OptimizerSettings settings;
};
LayoutFile read_layout_file(const SpecNode& root, SpecForm form = SpecForm::input);
LayoutFile read_layout_file(const std::string& path, SpecForm form = SpecForm::input);

// The problem alone (the whole file is read and checked all the same).
LayoutSpec read_layout_spec(const SpecNode& root, SpecForm form = SpecForm::input);
LayoutSpec read_layout_spec_file(const std::string& path, SpecForm form = SpecForm::input);

// The count at `key` of n in [lo, hi], or `auto` (empty: the algorithm
// chooses it by the problem, resolve() in optimize/); fallback when absent.
std::optional<int> read_count_or_auto(const SpecNode& n, std::string_view key, std::optional<int> fallback,
                                      long long lo, long long hi);

}  // namespace satlayout::layout
