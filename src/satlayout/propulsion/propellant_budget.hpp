#pragma once
// The lifetime propellant budget of a GEO mission flown by a thruster
// configuration (SPEC §5, docs/propulsion.md "Budget"). The mission is flown
// forward in time: the apogee raise at the launch mass, then every
// station-keeping manoeuvre of the plan and every listed manoeuvre in time
// order, the torque lines (wheel unloading, attitude) day by day, the
// disposal at the end of life. Each thruster burn uses the burn table about
// the CoM at the current fill (the allocation's fired pattern, its effective
// exhaust velocity) and the rocket equation at the current mass. The loaded
// propellant is sized so that exactly the residual is left at the end of
// life (secant iteration); the tanks follow from the mixture ratio,
// densities and ullage.
//
// For the optimiser: a PropellantBudget is built once per mission (the plan,
// which does not depend on the thrusters), evaluate() once per
// configuration; with record = false and a LifetimeBudget reused across
// calls, the flights do not allocate (the burn table's set-up does, a little).

#include "satlayout/propulsion/burn_table.hpp"
#include "satlayout/propulsion/mission_profile.hpp"

#include <array>
#include <string_view>
#include <vector>

namespace satlayout::propulsion {

enum class BudgetCategory { apogee_raise, north_south, east_west, maneuvers, disposal, unloading, attitude, residual };
inline constexpr int kBudgetCategories = 8;
inline constexpr EnumNames<BudgetCategory, kBudgetCategories> kBudgetCategoryNames{
    "budget line",
    {{{BudgetCategory::apogee_raise, "apogee_raise"}, {BudgetCategory::north_south, "north_south"},
      {BudgetCategory::east_west, "east_west"}, {BudgetCategory::maneuvers, "maneuvers"},
      {BudgetCategory::disposal, "disposal"}, {BudgetCategory::unloading, "unloading"},
      {BudgetCategory::attitude, "attitude"}, {BudgetCategory::residual, "residual"}}}};
constexpr const auto& enum_names(BudgetCategory) { return kBudgetCategoryNames; }

struct BudgetLine {
  double delta_v = 0;        //!< [m/s] nominal, summed over the line's burns (thruster lines: along the burn)
  double margin = 0;         //!< the line's margin (fraction of ΔV or momentum)
  double delta_v_flown = 0;  //!< [m/s] with the margin
  double momentum = 0;       //!< [N*m*s] torque lines, with the margin (unloading: also the burns' torque)
  int burns = 0;             //!< burns (torque lines: unloadings, when a threshold is given)
  double burn_time = 0;      //!< [s] thrusters on
  double propellant = 0;     //!< [kg] as flown, margin included
  double impulse = 0;        //!< [N*s] sum F t of the fired pulses
  double impulse_along = 0;  //!< [N*s] their part along the burn directions
  //! Fired efficiency of the line: impulse along / impulse (cosine and off-pulsing losses).
  double efficiency() const { return impulse > 0 ? impulse_along / impulse : 0.0; }
};

struct MassPoint {
  double time = 0;        //!< [s]
  double mass = 0;        //!< [kg] after the event
  double propellant = 0;  //!< [kg] left in the tanks (residual included)
  double fill = 0;        //!< propellant / loaded
  Eigen::Vector3d com_B = Eigen::Vector3d::Zero();  //!< [m]
};

struct BurnRecord {
  double time = 0;  //!< [s]
  BudgetCategory category = BudgetCategory::north_south;
  int maneuver = -1;  //!< index in the profile's manoeuvre list (category maneuvers)
  BurnDirection direction = BurnDirection::east;
  double delta_v = 0;           //!< [m/s] flown (margin included)
  double duration = 0;          //!< [s]
  double efficiency = 0;        //!< fired
  double exhaust_velocity = 0;  //!< [m/s] effective
  double propellant = 0;        //!< [kg]
  double mass_before = 0;       //!< [kg]
  double fill = 0;              //!< at the start of the burn
  double wheel_momentum = 0;    //!< [N*m*s] |fired torque| x duration, for the wheels to absorb
  double parasitic_delta_v = 0; //!< [m/s] across the burn direction
  int sample = 0;  //!< the nearest fill sample: burns.pattern(direction, sample) has its thrusters and on-times
};

struct TankSizing {
  double oxidiser_mass = 0, fuel_mass = 0;        //!< [kg] loaded
  double oxidiser_volume = 0, fuel_volume = 0;    //!< [m^3] all tanks, ullage included
  double oxidiser_tank_volume = 0, fuel_tank_volume = 0;  //!< [m^3] each tank
};

enum class BudgetStatus {
  ok,
  unattainable_burn,  //!< a burn the configuration cannot make (failing_* say which)
  no_solution,        //!< no propellant load covers the mission (the rocket equation runs away)
};
inline constexpr EnumNames<BudgetStatus, 3> kBudgetStatusNames{
    "budget status",
    {{{BudgetStatus::ok, "ok"}, {BudgetStatus::unattainable_burn, "unattainable_burn"},
      {BudgetStatus::no_solution, "no_solution"}}}};
constexpr const auto& enum_names(BudgetStatus) { return kBudgetStatusNames; }

struct LifetimeBudget {
  BudgetStatus status = BudgetStatus::ok;
  BudgetCategory failing_line = BudgetCategory::north_south;
  BurnDirection failing_direction = BurnDirection::east;
  double failing_time = 0;                        //!< [s]
  std::array<BudgetLine, kBudgetCategories> lines{};
  std::vector<BudgetLine> maneuver_lines;  //!< one per manoeuvre of the profile, in its order (lines[maneuvers]: their total)
  double usable_propellant = 0;  //!< [kg] burnt over the mission
  double loaded_propellant = 0;  //!< [kg] usable + residual
  double launch_mass = 0;        //!< [kg] dry + loaded
  double end_of_life_mass = 0;   //!< [kg] dry + residual
  int iterations = 0;            //!< flights of the sizing
  TankSizing tanks;
  BurnTable burns;               //!< the configuration's burns along the CoM path
  //! [kg per N*m*s] propellant per unit momentum of the torque lines at each fill sample
  std::array<double, BurnTable::kMaxSamples> unloading_cost{}, attitude_cost{};
  std::vector<MassPoint> mass_history;  //!< with record
  std::vector<BurnRecord> burn_log;     //!< with record
};

struct BudgetOptions {
  bool record = true;  //!< fill mass_history and burn_log (the report); off in the optimiser
  thrusters::LpSolver lp_solver = thrusters::LpSolver::fast;
};

class PropellantBudget {
 public:
  // Validates the profile (InputError) and plans the station keeping.
  explicit PropellantBudget(MissionProfile profile);

  const MissionProfile& profile() const { return profile_; }
  const StationKeepingPlan& plan() const { return plan_; }

  // The CoM path: the profile's tank model, else the configuration's CoM
  // list taken from full (first) to empty (last), evenly spaced in fill.
  ComAtFill com_path(const thrusters::ThrusterConfig& config) const;

  // Burn table and torque-line costs of the configuration into `out`.
  void prepare(const thrusters::ThrusterConfig& config, const ComAtFill& com, LifetimeBudget& out,
               const BudgetOptions& options = {}) const;
  // Flies the mission with `loaded` kg of propellant (prepare() first);
  // fills the lines (and with record the history and log). Returns the
  // propellant left at the end of life [kg] (negative: it ran out), NaN when
  // a burn is unattainable (out.status says which).
  double fly(double loaded, LifetimeBudget& out, bool record) const;
  // prepare(), then sizes the load (residual left at the end), then the tanks.
  void evaluate(const thrusters::ThrusterConfig& config, const ComAtFill& com, LifetimeBudget& out,
                const BudgetOptions& options = {}) const;
  void evaluate(const thrusters::ThrusterConfig& config, LifetimeBudget& out, const BudgetOptions& options = {}) const {
    evaluate(config, com_path(config), out, options);
  }

 private:
  struct Flight;
  MissionProfile profile_;
  StationKeepingPlan plan_;
  std::vector<int> maneuver_order_;  //!< the profile's manoeuvres by time
  std::array<bool, kBurnDirections> directions_{};
};

// Tanks for `loaded` kg of bipropellant.
TankSizing size_tanks(const PropellantSpec& spec, double loaded);

}  // namespace satlayout::propulsion
