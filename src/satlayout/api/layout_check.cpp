#include "satlayout/api/layout_check.hpp"

#include "satlayout/core/validation.hpp"
#include "satlayout/core/input_file.hpp"
#include "satlayout/io/spec_node.hpp"
#include "satlayout/io/text_table.hpp"
#include "satlayout/layout/layout_spec_reader.hpp"
#include "satlayout/report/layout_result_check.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace satlayout::api {
namespace {

std::string number(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : "-"; }

}  // namespace

void LayoutCheckRequest::validate() const {
  if (result_file.empty()) invalid_field("result_file", "", "must name a layout result file");
}

int LayoutCheckResult::violated() const {
  return static_cast<int>(std::count_if(report.constraints.begin(), report.constraints.end(),
                                        [](const layout::ConstraintCheck& c) { return !c.satisfied; }));
}

LayoutCheckResult run_layout_check(const LayoutCheckRequest& request, const RunHooks&) {
  request.validate();
  const SpecNode root = load_spec_file(request.result_file);
  // The claims, read strictly as JSON (types matter: feasible must be a
  // boolean, not the string "yes").
  nlohmann::json file;
  try {
    file = nlohmann::json::parse(read_input_file(request.result_file));
  } catch (const nlohmann::json::exception& e) {
    root.fail(fmt::format("a layout result must be JSON ({})", e.what()));
  }
  layout::check_result_claim_types(file, root);
  // Everything reported is recomputed from the geometry and masses.
  const layout::LayoutSpec spec = layout::read_layout_spec(root, layout::SpecForm::result);
  LayoutCheckResult r;
  r.result_file = request.result_file;
  r.report = layout::verify_layout(spec, layout::spec_pose(spec));
  r.disagreements = layout::result_disagreements(file, r.report);
  // A layout design result's design section, recomputed from its own input.
  for (auto& d : layout::design_disagreements(file, root, layout::spec_pose(spec))) r.disagreements.push_back(std::move(d));
  return r;
}

std::string layout_check_table(const LayoutCheckResult& result) {
  TextTable t({"constraint", "value", "sense", "limit", "margin", "unit", "ok"});
  for (const auto& c : result.report.constraints)
    t.add_row({c.name, number(c.value), c.at_most ? "<=" : ">=", number(c.limit), number(c.margin()),
               c.unit.empty() ? "-" : c.unit, c.satisfied ? "yes" : "NO"});
  return t.render();
}

std::string layout_check_verdict(const LayoutCheckResult& r) {
  return fmt::format("{}: {} ({} constraints, {} violated), objective {} kg*m^2{}\n", r.result_file,
                     r.ok() ? "feasible" : "NOT feasible", r.report.constraints.size(), r.violated(),
                     number(r.report.objective),
                     r.disagreements.empty() ? "" : fmt::format("; {} stored claims disagree", r.disagreements.size()));
}

}  // namespace satlayout::api
