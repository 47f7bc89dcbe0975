#pragma once
// The thermal model of a bus (docs/thermal.md, "Thermal model"): radiator
// panels, plates (floors, shelves: no view to space), units mounted on them
// with a dissipation per mode and operating limits, joints between panels
// and plates, an optional cavity node with which every inner surface
// exchanges radiation, and the load cases (hot: end of life, the largest
// dissipation, the worst Sun; cold: beginning of life, the least
// dissipation, in eclipse). build_network turns it into a ThermalNetwork and
// case_loads gives its loads; thermal_check.hpp solves and judges the cases.

#include "satlayout/thermal/flux_density.hpp"
#include "satlayout/thermal/radiator.hpp"
#include "satlayout/thermal/solar_input.hpp"
#include "satlayout/thermal/thermal_network.hpp"

#include <Eigen/Dense>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace satlayout::thermal {

struct TemperatureRange {
  double min = 0, max = 0;  //!< [K]
};

struct UnitThermal {
  std::vector<std::pair<std::string, double>> dissipation;  //!< per mode [W], in file order
  TemperatureRange operating;                                //!< [K]
  double interface_conductance = 0;                          //!< [W/K] unit to its mount
  double emissivity = 0;                                     //!< of its radiating surface (to the cavity)
  double radiating_area = 0;                                 //!< [m^2] 0: no radiation to the cavity
  double dissipation_in(const std::string& mode) const;      //!< [W]; 0 when the mode is not listed
  double max_dissipation() const;
  double min_dissipation() const;
};

// A unit on a mount (a radiator or a plate): on a radiator, its footprint
// in the panel frame places its heat (flux density, cells).
struct ThermalUnit {
  std::string name;
  std::string mount;
  UnitThermal thermal;
  std::optional<FluxSource> footprint;  //!< on a radiator: centre, size, angle (power: set per case)
};

struct Plate {
  std::string name;
  double area = 0;               //!< [m^2] one side
  double inner_emissivity = 0.85;  //!< both sides see the cavity
};

struct Joint {
  std::string a, b;        //!< radiator or plate names
  double conductance = 0;  //!< [W/K]
};

// Which dissipation a case takes: the largest or the least of each unit's
// modes, or one named mode.
struct DissipationChoice {
  enum class Rule { max, min, mode } rule = Rule::max;
  std::string mode;
};

enum class SunCase { worst, none };
inline constexpr EnumNames<SunCase, 2> kSunCaseNames{"sun case", {{{SunCase::worst, "worst"}, {SunCase::none, "none"}}}};
constexpr const auto& enum_names(SunCase) { return kSunCaseNames; }

struct LoadCase {
  std::string name;
  DissipationChoice dissipation;
  Life life = Life::eol;
  SunCase sun = SunCase::worst;
};
// hot (max, eol, worst) and cold (min, bol, none).
std::vector<LoadCase> default_load_cases();

struct ThermalSpec {
  std::vector<Radiator> radiators;
  std::vector<Plate> plates;
  std::vector<ThermalUnit> units;
  std::vector<Joint> joints;
  bool cavity = true;
  double space_temperature = 3;  //!< [K]
  SolarEnvironment solar;
  std::vector<LoadCase> cases = default_load_cases();
};

// Every broken rule (names, mounts, joints, limits, radiators, footprints).
void validate(const ThermalSpec& s);

// The network of a spec and where each part of the spec is in it.
struct BuiltNetwork {
  ThermalNetwork network;
  std::vector<int> unit_node;                 //!< per unit
  std::vector<std::vector<int>> radiator_cells;  //!< per radiator: its cell nodes, row-major along u
  std::vector<int> plate_node;                //!< per plate
  int cavity_node = -1;
};
BuiltNetwork build_network(const ThermalSpec& s);

// The heat load of every node in a case [W]: the units' dissipations, the
// radiators' absorbed external loads, shared by their cells in proportion
// to their area: the Earth's infrared (ε A q_IR, in every case) and, with
// the Sun, α of the case's life × A × (the worst input on their face + the
// Earth's albedo that day).
Eigen::VectorXd case_loads(const ThermalSpec& s, const BuiltNetwork& b, const LoadCase& c);
double unit_dissipation(const ThermalUnit& u, const DissipationChoice& choice);

}  // namespace satlayout::thermal
