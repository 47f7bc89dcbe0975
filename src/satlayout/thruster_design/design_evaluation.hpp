#pragma once
// Evaluation of one thruster configuration against a design spec (SPEC §2.5):
// for each CoM every demand is allocated (the spec's method) and fired (its
// minimum-on-time policy, starting afresh for each demand). Every figure of
// merit is that of the fired pulses, what the satellite does: the error
// |M - A F_fired| (eq. 15 after SPEC §2.3's policy), the total on-time sum t_p
// (eq. 17) and the fuel of the same pulses, the worst e_min (eq. 16); the
// commanded (allocated) error and on-time are kept beside them, never judged.
// Then the objective and every constraint with its value, limit and margin.
// The same function serves the optimiser's inner loop (detailed = false: no
// constraint list, nothing the objective does not need) and the re-check of
// a written file (detailed = true).

#include "satlayout/thruster_design/design_spec.hpp"

#include <limits>
#include <string>
#include <vector>

namespace satlayout::thruster_design {

struct ComTerms {
  Eigen::Vector3d com_B = Eigen::Vector3d::Zero();  //!< [m]
  double error = 0;          //!< [N*m] sum over demands of the fired error |M - A F_fired|
  double error_max = 0;      //!< [N*m] largest single-demand fired error
  double e_min = 0;          //!< [rad] worst over thrusters
  double total_on_time = 0;  //!< [s] sum over demands and thrusters of the fired t_p
  double fuel = 0;           //!< [kg] sum of mdot t_p of the fired pulses
  double study_fitness = 0;  //!< K1 error + K2 e_min + K3 total_on_time (fired)
  bool positive_spanning = false;
  int failures_breaking_spanning = 0;    //!< single failures after which the set no longer spans
  std::vector<double> demand_error;      //!< [N*m] per demand, fired
  // Beside the fired figures, never judged: what the allocator commanded.
  double commanded_error = 0;                //!< [N*m] sum over demands of |M - A F| (allocated)
  double commanded_on_time = 0;              //!< [s] sum of the commanded on-times F t_s / F_max
  std::vector<double> demand_commanded_error;  //!< [N*m] per demand, allocated
  // Detailed only, per demand and per thruster.
  std::vector<double> demand_on_time;            //!< [s] fired on-time of each demand
  std::vector<double> demand_commanded_on_time;  //!< [s] commanded on-time of each demand
  std::vector<double> on_time;                   //!< [s] per thruster, fired, summed over demands
  std::vector<double> thruster_commanded_on_time;  //!< [s] per thruster, commanded, summed over demands
};

// One constraint: satisfied iff margin >= 0 (plume: margin > 0, touching is a
// hit). margin = limit - value for "<=", value - limit for ">", value - limit
// for ">=".
struct ConstraintCheck {
  std::string name;      //!< "demand 3 error", "e_min", "positive spanning", "plume T2 -> north_array", ...
  int com = -1;          //!< index into the spec's CoMs; -1 = independent of the CoM (geometry)
  std::string relation;  //!< "<=", ">=" or ">"
  double value = 0, limit = 0, margin = 0;
  // The same quantity for the commanded (allocated) thrusts where it differs
  // from the fired one judged in `value` (a demand's error); NaN otherwise.
  double commanded_value = std::numeric_limits<double>::quiet_NaN();
  std::string unit;
  bool satisfied = true;
  double violation = 0;  //!< normalised, >= 0 (0 when satisfied); what the penalty adds
};

struct DesignEvaluation {
  std::vector<ComTerms> per_com;
  // Aggregated over the CoMs (worst = max, or mean, as the spec says); fired.
  double error = 0, e_min = 0, total_on_time = 0, fuel = 0, study_fitness = 0;
  double commanded_error = 0, commanded_on_time = 0;  //!< the allocator's, aggregated the same way
  std::vector<ConstraintCheck> constraints;  //!< detailed only
  double violation = 0;                      //!< sum of normalised violations
  bool feasible = true;
  std::vector<double> objectives;            //!< what the optimiser minimises (penalty included)
  int most_violated = -1;                    //!< index into constraints, -1 when feasible or not detailed
};

// The offset added to the objective of an infeasible design: larger than the
// objective of any feasible one, so every algorithm prefers feasibility.
double infeasible_offset(const DesignSpec& spec);

// A configuration (for example the reference) put in the design's context:
// the design's CoMs, control loop, appendages and plume half-angle replace
// its own, so that two configurations meet the same demands. Thrusters kept.
thrusters::ThrusterConfig in_design_context(const DesignSpec& spec, thrusters::ThrusterConfig config);

DesignEvaluation evaluate_design(const DesignSpec& spec, const thrusters::ThrusterConfig& config, bool detailed);

}  // namespace satlayout::thruster_design
