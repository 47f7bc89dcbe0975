#pragma once
// A GEO mission's propulsion profile (docs/propulsion.md "Mission profile"):
// what the satellite must do over its life and with which propellant, the
// input of the lifetime propellant budget (propellant_budget.hpp). SI units.

#include "satlayout/propulsion/station_keeping.hpp"
#include "satlayout/thrusters/firing.hpp"

#include <Eigen/Dense>

#include <optional>
#include <string>
#include <vector>

namespace satlayout::propulsion {

inline constexpr double kMaxOrbitRaise = 5e6;  //!< [m] largest disposal raise above GEO

// The apogee raise from the transfer orbit with the apogee engine (not
// allocated on the thrusters): ΔV at the full launch mass.
struct ApogeeRaise {
  double delta_v = 0;           //!< [m/s]
  double exhaust_velocity = 0;  //!< [m/s] (Isp [s] * g0)
  double efficiency = 1;        //!< thrust-line cosine loss etc.
  double margin = 0;            //!< ΔV fraction
};

// End-of-life re-orbit above GEO by the station-keeping thrusters (east
// burns): ΔV = v Δa / (2 r).
struct Disposal {
  double raise = 0;   //!< [m] Δa
  double margin = 0;  //!< ΔV fraction
};

// A torque line: angular momentum that thrusters must take out of (or put
// into) the satellite every day, e.g. the wheels' secular momentum from the
// disturbances (unloading) or attitude manoeuvres. Propellant per day
// = H / (L c η) with L the lever arm and c the exhaust velocity; with
// lever_arm 0 ("auto") L and c come from the configuration's least-propellant
// torque allocation about `axis` at each CoM (propellant = H sum(F_i / c_i) / |τ|).
struct TorqueLine {
  double momentum_per_day = 0;                      //!< [N*m*s] per day
  double lever_arm = 0;                             //!< [m]; 0: from the configuration
  Eigen::Vector3d axis_B = Eigen::Vector3d::UnitX();  //!< unit, for lever_arm 0
  double exhaust_velocity = 0;                      //!< [m/s]; 0: the configuration's thrusters (mean Isp)
  double efficiency = 1;                            //!< (0, 1]
  double threshold = 0;                             //!< [N*m*s] momentum per unloading (0: not counted)
  double margin = 0;                                //!< momentum fraction
};

// A one-off ΔV manoeuvre (relocation, collision avoidance, ...).
struct DeltaVManeuver {
  std::string name;
  double delta_v = 0;                            //!< [m/s]
  BurnDirection direction = BurnDirection::east;
  double time = 0;                               //!< [s] from the start of the mission
  double margin = 0;                             //!< ΔV fraction
};

// Bipropellant and its tanks (MON-3 / MMH, SPEC §5.5).
struct PropellantSpec {
  double mixture_ratio = 1.65;       //!< oxidiser / fuel mass
  double oxidiser_density = 1440;    //!< [kg/m^3]
  double fuel_density = 875;         //!< [kg/m^3]
  double ullage = 0.05;              //!< gas fraction of the tank volume at loading
  double residual = 0.02;            //!< fraction of the loaded propellant that cannot be used
  int oxidiser_tanks = 1;
  int fuel_tanks = 1;
};

// A simple tank model for the CoM as the tanks empty: the dry satellite and
// point masses at the tanks, each holding `fill` times its full load.
struct TankComModel {
  struct Tank {
    std::string name;
    Eigen::Vector3d position_B = Eigen::Vector3d::Zero();  //!< [m]
    double full_load = 0;                                   //!< [kg]
  };
  Eigen::Vector3d dry_com_B = Eigen::Vector3d::Zero();  //!< [m]
  std::vector<Tank> tanks;
};

struct MissionProfile {
  std::string name;
  double lifetime = 15 * 365.25 * 86'400.0;  //!< [s]
  double dry_mass = 0;                       //!< [kg] at the start of life, no propellant
  StationKeepingSpec station_keeping;
  thrusters::MinOnTimePolicy min_on_time = thrusters::MinOnTimePolicy::drop;  //!< for the burns
  double max_parasitic_ratio = 0.05;  //!< lateral force allowed per component, fraction of the force along the burn
  int allocation_samples = 5;         //!< fill samples of the burn table
  std::optional<ApogeeRaise> apogee_raise;
  std::optional<Disposal> disposal;
  std::optional<TorqueLine> unloading;
  std::optional<TorqueLine> attitude;
  std::vector<DeltaVManeuver> maneuvers;
  PropellantSpec propellant;
  std::optional<TankComModel> center_of_mass;  //!< absent: the configuration's CoM list, full to empty
};

// The model's rules (InputError naming the field as a key path of the
// mission-profile block, the value and the rule): physical bounds on every
// quantity, a given cycle that lets the satellite leave its box, the
// eccentricity share larger than the longitude box, a manoeuvre after the end
// of life, and so on (docs/propulsion.md lists them).
void validate(const MissionProfile& profile);

}  // namespace satlayout::propulsion
