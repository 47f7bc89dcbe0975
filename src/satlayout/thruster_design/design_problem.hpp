#pragma once
// The design problem as an optimiser sees it (pagmo's "problem" shape, kept
// apart from any algorithm): bounds, number of objectives, and a pure,
// thread-safe fitness of a decision vector. The encoding is described in
// design_encoding.hpp; evaluation in design_evaluation.hpp.

#include "satlayout/thruster_design/design_encoding.hpp"
#include "satlayout/thruster_design/design_evaluation.hpp"
#include "satlayout/thruster_design/design_spec.hpp"

#include <vector>

namespace satlayout::thruster_design {

class ThrusterDesignProblem {
 public:
  explicit ThrusterDesignProblem(DesignSpec spec);
  ThrusterDesignProblem(const ThrusterDesignProblem&) = delete;
  ThrusterDesignProblem& operator=(const ThrusterDesignProblem&) = delete;

  const DesignSpec& spec() const { return spec_; }
  const DesignEncoding& encoding() const { return encoding_; }
  int objectives() const { return spec_.objective == Objective::pareto ? 2 : 1; }

  // Objectives to minimise at x (penalty included). Safe to call from several threads.
  std::vector<double> fitness(const std::vector<double>& x) const;
  DesignEvaluation evaluate(const std::vector<double>& x, bool detailed = true) const;

  // The spec's initial configurations, encoded (clamped into the design space).
  struct Seed {
    std::vector<double> x;
    bool exact = false;  //!< the configuration lies in the design space
    std::string file;
  };
  const std::vector<Seed>& seeds() const { return seeds_; }

 private:
  DesignSpec spec_;
  DesignEncoding encoding_;
  std::vector<Seed> seeds_;
};

}  // namespace satlayout::thruster_design
