#pragma once
// The thruster configuration design problem as the user states it (SPEC §2.5,
// issue 8): the body, CoMs, control loop, thruster data and appendages shared
// with a thruster file, plus the design space (count, mounting faces, edge
// margin, exhaust cone, mirror symmetry), the demands, the objective and its
// constraints, and the optimiser's settings. Input format: docs/thruster-design.md.

#include "satlayout/core/enum_names.hpp"
#include "satlayout/thrusters/allocation.hpp"
#include "satlayout/thrusters/firing.hpp"
#include "satlayout/thrusters/thruster_config.hpp"

#include <Eigen/Dense>

#include <array>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

namespace satlayout::thruster_design {

// The six faces of the body box, in the order of kAxisNames (+x, -x, +y, -y, +z, -z).
enum class Face { px, nx, py, ny, pz, nz };
inline constexpr std::array<Face, 6> kAllFaces{Face::px, Face::nx, Face::py, Face::ny, Face::pz, Face::nz};
inline constexpr EnumNames<Face, 6> kFaceNames{
    "face",
    {{{Face::px, "+x"}, {Face::nx, "-x"}, {Face::py, "+y"}, {Face::ny, "-y"}, {Face::pz, "+z"}, {Face::nz, "-z"}}}};
constexpr const auto& enum_names(Face) { return kFaceNames; }  //!< "+x" ... "-z"
int face_axis(Face f);                              //!< 0, 1, 2
double face_sign(Face f);                           //!< +1 or -1
Eigen::Vector3d face_normal(Face f);                //!< outward unit normal

enum class Objective { study, fuel, pareto };
inline constexpr EnumNames<Objective, 3> kObjectiveNames{
    "objective", {{{Objective::study, "study"}, {Objective::fuel, "fuel"}, {Objective::pareto, "pareto"}}}};
constexpr const auto& enum_names(Objective) { return kObjectiveNames; }

// How the objective of several CoMs is combined (constraints hold at every CoM).
enum class ComAggregate { worst, mean };
inline constexpr EnumNames<ComAggregate, 2> kComAggregateNames{
    "CoM aggregate", {{{ComAggregate::worst, "worst"}, {ComAggregate::mean, "mean"}}}};
constexpr const auto& enum_names(ComAggregate) { return kComAggregateNames; }

// Mirror plane through the body centre, normal to this axis; none = no pairs.
enum class Symmetry { none, x, y, z };
inline constexpr EnumNames<Symmetry, 4> kSymmetryNames{
    "symmetry", {{{Symmetry::none, "none"}, {Symmetry::x, "x"}, {Symmetry::y, "y"}, {Symmetry::z, "z"}}}};
constexpr const auto& enum_names(Symmetry) { return kSymmetryNames; }

// Study T's eq. 18 weights; the defaults are its published Table 7 preset.
struct StudyWeights {
  double k1 = 100;  //!< per N*m of summed demand error
  double k2 = -99;  //!< per rad of worst e_min (negative as published: rewards a larger e_min)
  double k3 = 12;   //!< per s of total on-time
};

// Constraints of the `fuel` and `pareto` objectives; the demand tolerance
// holds for every objective (`study` too).
struct FuelConstraints {
  double demand_tolerance = 1e-6;                                     //!< [N*m] fired |M - A F_fired| per demand
  double pointing_budget = std::numeric_limits<double>::infinity();  //!< [rad] worst e_min
  bool positive_spanning = true;
  bool single_failure_tolerant = false;  //!< positive spanning with any one thruster failed
};

struct OptimizerSettings {
  std::string algorithm = "de";  //!< de | ga | sade | pso | cmaes | nsga2 (names checked by optimize/)
  int population = 50;
  int generations = 400;
  std::uint64_t seed = 1;
  int threads = 1;
  bool polish = false;          //!< NLopt derivative-free polish of the best individual
  int polish_evaluations = 2000;
};

struct DesignSpec {
  std::string file;  //!< the design file, for messages
  thrusters::ThrusterConfig base;  //!< shared blocks; thrusters empty
  thrusters::Thruster thruster_template;  //!< F_max, Isp, t_min of every designed thruster

  int count = 6;
  // Allowed faces per free thruster: count entries, or count/2 with symmetry
  // (one per pair; the mirror takes the mirrored face).
  std::vector<std::vector<Face>> faces;
  double edge_margin = 0;                  //!< [m] from every edge of the face
  double max_exhaust_angle = 80.0 * std::numbers::pi / 180.0;  //!< [rad] exhaust vs outward normal, <= pi/2
  Symmetry symmetry = Symmetry::none;

  std::vector<std::string> initial_files;
  std::vector<thrusters::ThrusterConfig> initial;  //!< seed individuals
  std::string reference_file;                       //!< empty: none
  thrusters::ThrusterConfig reference;              //!< compared against in the outputs

  std::vector<Eigen::Vector3d> demands;  //!< [N*m] body axes
  Objective objective = Objective::study;
  StudyWeights weights;
  FuelConstraints constraints;
  ComAggregate com_aggregate = ComAggregate::worst;
  thrusters::AllocationMethod allocation = thrusters::AllocationMethod::redistributed;
  thrusters::MinOnTimePolicy min_on_time = thrusters::MinOnTimePolicy::drop;
  OptimizerSettings optimizer;

  bool has_reference() const { return !reference_file.empty(); }
  int free_thrusters() const { return symmetry == Symmetry::none ? count : count / 2; }
};

// Every rule of a design spec, whoever built it; throws one InputError naming
// the file, the field, its value and the rule of every rule broken.
void validate(const DesignSpec& spec);

// Study T's shorthand: magnitude m about +-X, +-Y, +-Z and along the eight
// cube diagonals (each of norm m): 14 demands.
std::vector<Eigen::Vector3d> axes_and_diagonals(double magnitude);

}  // namespace satlayout::thruster_design
