#include "satlayout/thruster_design/design_problem.hpp"

namespace satlayout::thruster_design {

ThrusterDesignProblem::ThrusterDesignProblem(DesignSpec spec) : spec_(std::move(spec)), encoding_(spec_) {
  validate(spec_);
  for (std::size_t i = 0; i < spec_.initial.size(); ++i) {
    Seed s;
    s.x = encoding_.encode(spec_.initial[i], &s.exact);
    s.file = i < spec_.initial_files.size() ? spec_.initial_files[i] : std::string();
    seeds_.push_back(std::move(s));
  }
}

std::vector<double> ThrusterDesignProblem::fitness(const std::vector<double>& x) const {
  return evaluate(x, false).objectives;
}

DesignEvaluation ThrusterDesignProblem::evaluate(const std::vector<double>& x, bool detailed) const {
  // One configuration per call (thread-local scratch would tie results to threads).
  thrusters::ThrusterConfig config;
  encoding_.decode_into(x, config);
  return evaluate_design(spec_, config, detailed);
}

}  // namespace satlayout::thruster_design
