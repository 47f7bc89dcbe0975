#include "fuzz_entry.hpp"

#include "satlayout/core/error.hpp"
#include "satlayout/io/json_output.hpp"
#include "satlayout/io/spec_node.hpp"
#include "satlayout/layout/layout_problem.hpp"
#include "satlayout/layout/layout_spec_reader.hpp"
#include "satlayout/layout/layout_verifier.hpp"
#include "satlayout/mass/mass_properties.hpp"
#include "satlayout/mass/parts_reader.hpp"
#include "satlayout/report/layout_result_json.hpp"
#include "satlayout/report/mass_json.hpp"
#include "satlayout/report/thruster_report.hpp"
#include "satlayout/thrusters/thruster_analysis.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

#include <stdexcept>

namespace satlayout::fuzz {
namespace {

// The name used in messages, as a file name would be.
constexpr const char* kInputName = "fuzz-input.yaml";

template <class Body>
Verdict guarded(Body&& body) {
  try {
    body();
    return Verdict::accepted;
  } catch (const InputError&) {
    return Verdict::rejected;
  } catch (const UsageError&) {
    return Verdict::rejected;
  }
}

SpecNode load(std::string_view bytes) {
  SpecNode root = load_spec_text(std::string(bytes), kInputName);
  if (!root.is_map()) root.fail("the file must hold a YAML map at its top level");
  return root;
}

}  // namespace

Verdict parts_reader(std::string_view bytes) {
  return guarded([&] {
    const auto parts = read_parts_spec(load(bytes));
    require_finite_json(to_json(compute_mass_properties(parts)), "the mass properties");
  });
}

Verdict thruster_reader(std::string_view bytes) {
  return guarded([&] {
    auto config = thrusters::read_thruster_config(load(bytes));
    // The nominal CoM only: the analysis of the others is the same code.
    config.com_B.resize(1);
    const auto analyses = thrusters::analyze(config);
    require_finite_json(thrusters::analysis_to_json(config, analyses), "the thruster analysis");
  });
}

Verdict layout_reader(std::string_view bytes) {
  return guarded([&] {
    const auto file = layout::read_layout_file(load(bytes), layout::SpecForm::input);
    const layout::LayoutProblem problem(file.spec);
    (void)layout::resolve(file.settings, problem);
  });
}

Verdict result_reader(std::string_view bytes) {
  return guarded([&] {
    const auto [spec, given] = layout::read_layout_file(load(bytes), layout::SpecForm::result);
    const auto pose = layout::spec_pose(spec);
    const auto report = layout::verify_layout(spec, pose);
    const auto settings = layout::resolve(given, layout::LayoutProblem(spec));
    require_finite_json(layout::layout_result_json(spec, settings, pose, report, nullptr, nullptr), "the layout result");
  });
}

std::vector<std::string> target_names() { return {"parts", "thrusters", "layout", "result"}; }

Verdict run_target(const std::string& name, std::string_view bytes) {
  if (name == "parts") return parts_reader(bytes);
  if (name == "thrusters") return thruster_reader(bytes);
  if (name == "layout") return layout_reader(bytes);
  if (name == "result") return result_reader(bytes);
  throw std::invalid_argument("unknown fuzz target '" + name + "'");
}

}  // namespace satlayout::fuzz
