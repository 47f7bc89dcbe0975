#pragma once
// What each stage of the design pipeline hands to the later stages and to
// design.json, as typed values (docs/design-pipeline.md, "Stage data").
// Each type has one JSON definition (to_json / from_json, the nlohmann
// macros below), used both to write a stage's stage.json and to read it
// back when the stage is reused; validate() checks what a record read back
// must hold, so a damaged or edited stage.json is never used (the stage
// runs again: stage_cache.hpp). SI units: m, kg, kg*m^2, N*m, s, rad.

#include <nlohmann/json.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace satlayout::design {

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<Vec3, 3>;

// One point of the CoM path (com_path.hpp).
struct CoMPoint {
  std::string label;   //!< "launch", "orbit, fill 0.5", "end of life"
  double fill = 0;     //!< propellant fill fraction, 1 full .. 0 empty
  std::string arrays;  //!< "stowed" | "deployed"
  double mass = 0;     //!< [kg]
  Vec3 com{};          //!< [m] bus frame
  Mat3 inertia{};      //!< [kg*m^2] about the CoM, bus axes
};

struct StabilityRow {
  std::string name;  //!< g7 .. g11
  double value = 0, limit = 0;  //!< [kg*m^2] value <= limit holds
};

// Stage 1: the bus configuration, its detail layout and the CoM path.
struct BusStageData {
  Vec3 size{};                   //!< [m] bus box
  int floors = 0;
  double wet_mass = 0;           //!< [kg]
  double capacity = 0;           //!< [kg] launcher capacity
  double margin = 0, required_margin = 0;  //!< launch mass margin, share of the capacity
  double lateral_hz = 0, lateral_min_hz = 0, axial_hz = 0, axial_min_hz = 0;  //!< [Hz] first modes (launch)
  bool feasible = false;         //!< the best detail-layout run is exactly feasible
  int feasible_runs = 0, runs = 0;
  std::string assignment_method;
  std::vector<StabilityRow> stability;  //!< end of life
  std::vector<std::string> plans;       //!< the floor plans, relative to the stage folder
  std::vector<CoMPoint> path;           //!< launch first, end of life last
  void validate() const;
};

struct ThrusterRequirement {
  std::string name;
  int com = -1;  //!< index into the CoM path; -1 independent of the CoM
  std::string relation;  //!< "<=", ">=", ">"
  double value = 0, limit = 0;
  std::string unit;
  bool satisfied = false;
  std::optional<double> commanded_value;  //!< beside a fired error: the commanded (allocated) one; shown, never judged
};

// Stage 2: the designed thrusters, judged from the written best.yaml.
struct ThrusterStageData {
  int thrusters = 0;
  double objective = 0;      //!< the optimiser's best objective
  double total_on_time = 0;  //!< [s] of the fired pulses, over the demands (aggregated over the CoMs)
  double e_min = 0;          //!< [rad]
  bool feasible = false;
  long long evaluations = 0;
  int generations = 0, population = 0;
  std::string algorithm;
  double max_demand = 0;     //!< [N*m] the largest demand
  std::vector<ThrusterRequirement> constraints;
  void validate() const;
};

struct CapabilityEnd {
  std::string label;  //!< "launch" | "end of life"
  Vec3 com{};         //!< [m]
  bool positive_spanning = false;
  double capability_radius = 0;        //!< [N*m]
  std::array<double, 6> max_torque{};  //!< [N*m] along +x, -x, +y, -y, +z, -z
  double e_min_worst = 0;              //!< [rad]
  std::string e_min_worst_thruster;
};

// Stage 3: capability at both ends of the CoM path.
struct AnalyzeStageData {
  std::vector<CapabilityEnd> ends;  //!< launch, end of life
  void validate() const;
};

struct SimulatedCase {
  std::string name, end, maneuver;  //!< "launch-slew-5deg", "launch", "slew-5deg"
  double fuel = 0;                  //!< [kg]
  double total_on_time = 0;         //!< [s]
  long pulses = 0;
  double max_error = 0;             //!< [rad]
  std::optional<double> max_error_after_settling;  //!< [rad]; empty: never settled
  std::optional<double> settling_time;             //!< [s]; empty: never settled
  double final_error = 0;           //!< [rad]
};

// Stage 4: the closed-loop runs at both ends.
struct SimulateStageData {
  std::vector<SimulatedCase> runs;
  void validate() const;
};

}  // namespace satlayout::design

// std::optional as null or the value (nlohmann 3.11 has no built-in form).
namespace nlohmann {
template <class T>
struct adl_serializer<std::optional<T>> {
  static void to_json(json& j, const std::optional<T>& v) { j = v ? json(*v) : json(nullptr); }
  static void from_json(const json& j, std::optional<T>& v) { v = j.is_null() ? std::nullopt : std::optional<T>(j.get<T>()); }
};
}  // namespace nlohmann

namespace satlayout::design {

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(CoMPoint, label, fill, arrays, mass, com, inertia)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(StabilityRow, name, value, limit)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(BusStageData, size, floors, wet_mass, capacity, margin, required_margin, lateral_hz,
                                   lateral_min_hz, axial_hz, axial_min_hz, feasible, feasible_runs, runs,
                                   assignment_method, stability, plans, path)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ThrusterRequirement, name, com, relation, value, limit, unit, satisfied,
                                   commanded_value)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ThrusterStageData, thrusters, objective, total_on_time, e_min, feasible, evaluations,
                                   generations, population, algorithm, max_demand, constraints)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(CapabilityEnd, label, com, positive_spanning, capability_radius, max_torque,
                                   e_min_worst, e_min_worst_thruster)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(AnalyzeStageData, ends)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(SimulatedCase, name, end, maneuver, fuel, total_on_time, pulses, max_error,
                                   max_error_after_settling, settling_time, final_error)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(SimulateStageData, runs)

// The data of a stage record read back: from_json, then validate().
// Throws std::runtime_error saying what is wrong (a missing key, a wrong
// type, a rule of validate()).
template <class T>
T stage_data_from_json(const nlohmann::json& j) {
  T data;
  try {
    data = j.get<T>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(e.what());
  }
  data.validate();
  return data;
}

}  // namespace satlayout::design
