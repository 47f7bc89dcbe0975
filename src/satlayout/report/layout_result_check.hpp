#pragma once
// What `satlayout layout check` compares: the claims a result.json makes
// (feasible, objective, mass_properties, every constraints[] entry, and the
// `design` section of a `layout design` result) against the verification
// recomputed from the geometry and masses in the same file.
// A claim of the wrong type (feasible: "yes", a missing or foreign format)
// is malformed input (InputError, exit 2); a claim that disagrees with the
// recomputation is a disagreement (exit 3).

#include "satlayout/io/spec_node.hpp"
#include "satlayout/layout/layout_verifier.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace satlayout::layout {

// Throws InputError (at the key's line in `root`) when `format` is missing or
// not kLayoutResultFormat, or a claim has the wrong JSON type.
void check_result_claim_types(const nlohmann::json& file, const SpecNode& root);

// One line per stored claim that differs from `recomputed` (relative
// tolerance 1e-9 on numbers); empty when the file agrees.
std::vector<std::string> result_disagreements(const nlohmann::json& file, const VerificationReport& recomputed);

// The claims of the `design` section of a `layout design` result,
// recomputed from the section's own input (design.input, the bus file's
// text) with the functions that made them (bus/): the configuration (bus
// box, floors, tanks, derived numbers), the mass budget, the modal estimate
// and the launch and nominal conditions at the file's pose, the primary
// layout's heights and areas for its floors, and the layout section itself
// (units, fixed parts, floors and rules the input and those floors imply).
// Not recomputed: the optimisation's history (attempts, runs, statistics,
// the solver's objective, bound and node count). One line per claim that
// differs (claim, stored value, recomputed value); empty without a design
// section. Throws InputError (at the key's line in `root`) when the section
// is malformed or its input does not read.
std::vector<std::string> design_disagreements(const nlohmann::json& file, const SpecNode& root, const Pose& pose);

}  // namespace satlayout::layout
