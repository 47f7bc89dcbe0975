#pragma once
// Design specs for the thruster_design tests, from the bundled examples.
#include <string>

#include "satlayout/thruster_design/design_reader.hpp"

namespace satlayout::testing {

inline std::string example_path(const std::string& f) {
  return std::string(SATLAYOUT_SOURCE_DIR) + "/examples/thrusters/" + f;
}

inline thruster_design::DesignSpec study_t_spec() {
  return thruster_design::read_design_spec_file(example_path("study-t.yaml"));
}

}  // namespace satlayout::testing
