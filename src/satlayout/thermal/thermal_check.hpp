#pragma once
// The thermal check of a bus (docs/thermal.md, "Thermal check"): every load
// case of a ThermalSpec solved on its network, each unit's temperature
// against its operating limits, each radiator's temperature against its
// maximum, and the direct radiator loads and flux densities a layout
// constraint will use, against the worst-case capacity and the flux limit.

#include "satlayout/thermal/thermal_model.hpp"

#include <optional>
#include <string>
#include <vector>

namespace satlayout::thermal {

struct UnitTemperature {
  std::string name;
  double temperature = 0;  //!< [K]
  TemperatureRange operating;
  double margin_hot = 0;   //!< [K] max − T
  double margin_cold = 0;  //!< [K] T − min
  bool within() const { return margin_hot >= 0 && margin_cold >= 0; }
};

struct RadiatorState {
  std::string name;
  double temperature = 0;      //!< [K] the hottest cell
  double max_temperature = 0;  //!< [K]
  double absorbed_external = 0;     //!< [W] Sun, albedo and Earth infrared absorbed on its outer face
  double to_space = 0;         //!< [W]
  double from_bus = 0;         //!< [W] to_space − absorbed_external: the heat the bus gives it
  bool within() const { return temperature <= max_temperature; }
};

struct CaseResult {
  LoadCase load_case;
  NetworkSolution solution;
  std::vector<UnitTemperature> units;
  std::vector<RadiatorState> radiators;
  double dissipation = 0;   //!< [W] Σ units
  double absorbed_external = 0;  //!< [W] Σ radiators (Sun, albedo, Earth infrared)
  double balance_error = 0; //!< |Σ loads − Σ to space| / Σ loads
};

// A radiator's direct load (its units' dissipation plus its share of the
// dissipation of units on plates, shared by radiating area: the linear rule
// a layout constraint uses) against its capacity in the worst case, and the
// smeared flux density of its units against its limit.
struct RadiatorCheck {
  std::string name;
  RadiatorCapacity capacity;  //!< worst Sun, end of life
  double mounted = 0;         //!< [W] units on it (largest dissipation)
  double cavity_share = 0;    //!< [W] its share of the plates' units
  double load = 0;            //!< [W] mounted + cavity_share
  double margin = 0;          //!< [W] capacity − load
  FluxPeak flux;              //!< largest smeared density (no units with a footprint: 0)
  std::optional<double> flux_limit;  //!< [W/m^2]; none: not checked (radiator.hpp)
  bool within() const { return margin >= 0 && (!flux_limit || flux.density <= *flux_limit); }
};

// The direct loads of the north and the south radiators (RadiatorCheck.load
// summed per face): the layout keeps their imbalance |N − S| / (N + S)
// within a tolerance, so that neither panel runs hot while the other has
// capacity left (docs/thermal.md, "North/south balance").
struct NorthSouthBalance {
  double north = 0, south = 0;  //!< [W]
  double imbalance() const;     //!< |N − S| / (N + S); 0 when both are 0
};
NorthSouthBalance north_south_balance(const ThermalSpec& s, const std::vector<RadiatorCheck>& checks);

struct ThermalCheck {
  std::vector<CaseResult> cases;
  std::vector<RadiatorCheck> radiators;
  NorthSouthBalance north_south;
  //! Every unit within its limits and every radiator below its maximum in
  //! every case, every radiator's load within its capacity and its flux limit.
  bool within() const;
};

ThermalCheck check_thermal(const ThermalSpec& s, const SolveOptions& options = {});
std::vector<RadiatorCheck> radiator_checks(const ThermalSpec& s);

}  // namespace satlayout::thermal
