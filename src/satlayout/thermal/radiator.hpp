#pragma once
// A radiator panel and what it can reject (docs/thermal.md, "Radiators"):
// a flat panel with no view to other surfaces but the Earth, its outer face
// at its maximum temperature, rejects
// Q = ε σ A (T⁴ − T_sink⁴) − α A (q_solar + q_albedo) − ε A q_IR, with
// q_solar the worst solar input on its face (solar_input.hpp), the Earth's
// infrared and albedo through the face's view factor, α at the end of life.

#include "satlayout/core/enum_names.hpp"
#include "satlayout/thermal/solar_input.hpp"

#include <Eigen/Dense>

#include <optional>
#include <string>

namespace satlayout::thermal {

// Beginning or end of life: optical solar reflectors darken in orbit
// (α ≈ 0.08 new, 0.2–0.25 after 15 years).
enum class Life { bol, eol };
inline constexpr EnumNames<Life, 2> kLifeNames{"life", {{{Life::bol, "bol"}, {Life::eol, "eol"}}}};
constexpr const auto& enum_names(Life) { return kLifeNames; }

struct Surface {
  double emissivity = 0.8;         //!< ε, infrared
  double absorptivity_bol = 0.08;  //!< α, solar, beginning of life
  double absorptivity_eol = 0.22;  //!< α, solar, end of life
  double absorptivity(Life life) const { return life == Life::bol ? absorptivity_bol : absorptivity_eol; }
};

// How heat spreads in the panel: embedded heat pipes make it one isothermal
// node; without them the panel conducts in its plane only (face sheets),
// and the local heat-flux density decides (flux_density.hpp).
enum class Spreading { heat_pipes, none };
inline constexpr EnumNames<Spreading, 2> kSpreadingNames{
    "spreading", {{{Spreading::heat_pipes, "heat_pipes"}, {Spreading::none, "none"}}}};
constexpr const auto& enum_names(Spreading) { return kSpreadingNames; }

struct Radiator {
  std::string name;
  BodyFace face = BodyFace::north;
  Eigen::Vector2d size = Eigen::Vector2d::Zero();  //!< [m] the panel's rectangle in its own (u, v) frame, centred
  double area = 0;               //!< [m^2] radiating area (<= the rectangle's)
  Surface surface;               //!< outer (space-facing) surface
  double inner_emissivity = 0.85;  //!< ε of the inner face (to the cavity)
  double max_temperature = 0;    //!< [K] the hottest the radiating face may be
  Spreading spreading = Spreading::heat_pipes;
  double spreading_radius = 0;   //!< [m] how far a unit's heat spreads around its footprint
  std::optional<double> max_flux_density;  //!< [W/m^2] smeared-flux limit (default: flux_density_limit)
  Eigen::Vector2i cells{1, 1};   //!< network nodes along u, v (more than one only without heat pipes)
  double in_plane_conductance = 0;  //!< [W/K] k·t of the face sheets (per square), for cells > 1
};

// Every broken rule at "<prefix>.<field>" (prefix "radiators[2]").
void validate(const Radiator& r, const std::string& prefix);

// What else the outer face receives and sees besides the Sun: the Earth's
// infrared and the sunlight it reflects (incident on the face, before ε and
// α), and the sink it radiates to.
struct ExternalLoads {
  double earth_infrared = 0;    //!< [W/m^2] F q_IR
  double albedo = 0;            //!< [W/m^2] F a S (full phase: the worst)
  double sink_temperature = 0;  //!< [K]
};
// On a face in the normal attitude on a day of solar flux `solar_flux`.
ExternalLoads earth_loads(BodyFace face, const SolarEnvironment& env, double solar_flux, double sink_temperature);

// The rejection of a radiator at its maximum temperature under a solar flux:
// Q = ε σ A (T_max⁴ − T_sink⁴) − α A (q_solar + q_albedo) − ε A q_IR.
struct RadiatorCapacity {
  double solar_flux = 0;   //!< [W/m^2] q_solar on its face (before α)
  ExternalLoads external;  //!< Earth infrared, albedo, sink
  double emitted = 0;      //!< [W] ε σ A (T_max⁴ − T_sink⁴)
  double absorbed = 0;     //!< [W] α A q_solar
  double absorbed_earth = 0;  //!< [W] ε A q_IR + α A q_albedo
  double capacity = 0;     //!< [W] emitted − absorbed − absorbed_earth: the dissipation it can take (negative: none)
  double areal = 0;        //!< [W/m^2] capacity / A
};
RadiatorCapacity radiator_capacity(const Radiator& r, double solar_flux, Life life, const ExternalLoads& external = {});
// At the worst solar input on its face over the year (end of life), with
// the Earth's infrared and albedo on that day and the sink.
RadiatorCapacity worst_case_capacity(const Radiator& r, const SolarEnvironment& env, double sink_temperature = 0);

// The limit of the smeared heat-flux density [W/m^2]: the radiator's own
// (max_flux_density); else, without heat pipes, the areal capacity (what a
// patch of the panel can reject at T_max when no heat leaves it sideways);
// else none (heat pipes carry the heat across the panel: only a limit of
// the pipes or the interfaces, given, applies).
std::optional<double> flux_density_limit(const Radiator& r, const RadiatorCapacity& c);

// The conduction length of a radiating fin, sqrt(k t / (4 ε σ T³)) [m]:
// how far heat spreads in face sheets of sheet conductance k t [W/K] that
// radiate at temperature T — a natural spreading_radius without heat pipes.
double fin_length(double in_plane_conductance, double emissivity, double temperature);

}  // namespace satlayout::thermal
