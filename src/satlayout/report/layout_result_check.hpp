#pragma once
// What `satlayout layout check` compares: the claims a result.json makes
// (feasible, objective, mass_properties, every constraints[] entry) against
// the verification recomputed from the geometry and masses in the same file.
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

}  // namespace satlayout::layout
