#pragma once
// Exact re-verification of a layout result file (docs/layout.md): every
// constraint, the objective and the mass properties recomputed from the
// geometry and masses in the file, and compared with the claims it stores.
// What `satlayout layout check` computes and prints.
//
//   const auto r = api::run_layout_check({"out/teng/result.json"});
//   r.ok();                 // feasible and every stored claim agrees
//   std::fputs(api::layout_check_table(r).c_str(), stdout);

#include "satlayout/api/run_hooks.hpp"
#include "satlayout/layout/layout_verifier.hpp"

#include <string>
#include <vector>

namespace satlayout::api {

struct LayoutCheckRequest {
  std::string result_file;  //!< result.json of `layout optimize` or `layout design`
  void validate() const;
};

struct LayoutCheckResult {
  std::string result_file;
  layout::VerificationReport report;       //!< recomputed from the file's geometry and masses
  std::vector<std::string> disagreements;  //!< one line per stored claim that differs

  bool ok() const { return report.feasible && disagreements.empty(); }
  int violated() const;  //!< constraints not satisfied
};

// A malformed file (not JSON, claims of the wrong type, a foreign format) is
// an InputError naming the file, line and key; a disagreement is a result.
LayoutCheckResult run_layout_check(const LayoutCheckRequest& request, const RunHooks& hooks = {});

// The table of every constraint (value, sense, limit, margin, unit, ok) and
// the verdict line the command prints.
std::string layout_check_table(const LayoutCheckResult& result);
std::string layout_check_verdict(const LayoutCheckResult& result);

}  // namespace satlayout::api
