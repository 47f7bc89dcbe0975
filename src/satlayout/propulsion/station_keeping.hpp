#pragma once
// GEO station keeping (SPEC §5.1, docs/propulsion.md): the box, the drifts
// that push the satellite out of it, and the manoeuvre plan that keeps it in.
//  - north-south: the inclination drifts (inclination_drift.hpp); every
//    cycle a plane change cancels what accumulated, ΔV = 2 v sin(Δi/2).
//    Cycle from the box: the drift across the box, 2 i_box / rate_max.
//  - east-west: the longitude accelerates (longitude_drift.hpp); every cycle
//    a tangential ΔV D = (r/3) |λ''| T reverses the drift rate (the
//    parabola across the box's drift share 2 (Δλ - 2 e_max), cycle
//    4 sqrt((Δλ - 2 e_max) / |λ''|), at most kMaxEastWestCycle), and the
//    same cycle's pair of burns also corrects the eccentricity
//    (eccentricity_control.hpp): E = rate_e T. Burns (D + E)/2 along the drift
//    correction and (D - E)/2 (opposite when negative), 12 h apart: total
//    max(D, E).
// Body frame in normal attitude (docs/attitude-simulation.md): +X along the
// velocity (east), +Y = -orbit normal (south), +Z nadir.

#include "satlayout/propulsion/inclination_drift.hpp"

#include "satlayout/core/enum_names.hpp"

#include <Eigen/Dense>

#include <string_view>
#include <vector>

namespace satlayout::propulsion {

enum class BurnDirection { east, west, north, south };
inline constexpr int kBurnDirections = 4;
inline constexpr BurnDirection kAllBurnDirections[] = {BurnDirection::east, BurnDirection::west, BurnDirection::north,
                                                       BurnDirection::south};

inline constexpr EnumNames<BurnDirection, 4> kBurnDirectionNames{
    "burn direction",
    {{{BurnDirection::east, "east"}, {BurnDirection::west, "west"}, {BurnDirection::north, "north"},
      {BurnDirection::south, "south"}}}};
constexpr const auto& enum_names(BurnDirection) { return kBurnDirectionNames; }

// The force direction in body axes: east +X, west -X, north -Y, south +Y.
Eigen::Vector3d burn_direction_B(BurnDirection d);
inline BurnDirection opposite(BurnDirection d) {
  switch (d) {
    case BurnDirection::east: return BurnDirection::west;
    case BurnDirection::west: return BurnDirection::east;
    case BurnDirection::north: return BurnDirection::south;
    case BurnDirection::south: return BurnDirection::north;
  }
  return d;
}

// Which thrusters correct the inclination: north and south burns in turn
// (the first north), or one side only (at the other node).
enum class NorthSouthThrust { alternate, north, south };
inline constexpr EnumNames<NorthSouthThrust, 3> kNorthSouthThrustNames{
    "north-south thrust",
    {{{NorthSouthThrust::alternate, "alternate"}, {NorthSouthThrust::north, "north"}, {NorthSouthThrust::south, "south"}}}};
constexpr const auto& enum_names(NorthSouthThrust) { return kNorthSouthThrustNames; }

inline constexpr double kMaxEastWestCycle = 28 * 86'400.0;  //!< [s] derived east-west cycles are capped here

struct StationKeepingSpec {
  double longitude = 0;                           //!< [rad] east positive
  double longitude_box = 0.05 * 0.017453292519943295;    //!< [rad] half-width of the box
  double inclination_box = 0.05 * 0.017453292519943295;  //!< [rad] largest inclination
  InclinationDrift inclination_drift;
  NorthSouthThrust north_south_thrust = NorthSouthThrust::alternate;
  double north_south_cycle = 0;  //!< [s] 0: from the box
  double east_west_cycle = 0;    //!< [s] 0: from the box
  double srp_area = 0;           //!< [m^2] facing the Sun (0: no eccentricity control)
  double srp_coefficient = 1.3;  //!< C_R: 1 absorbed, 2 specular
  double eccentricity_max = 0;   //!< radius kept by the control; 0: a quarter of the longitude box (rad)
  double north_south_margin = 0;  //!< ΔV margin (fraction)
  double east_west_margin = 0;    //!< ΔV margin (fraction), on drift and eccentricity control
};

enum class StationKeepingKind { north_south, east_west };

struct StationKeepingEvent {
  double time = 0;  //!< [s] from the start of the mission
  StationKeepingKind kind = StationKeepingKind::north_south;
  BurnDirection direction = BurnDirection::north;  //!< north-south: the burn; east-west: the drift correction's
  double delta_v = 0;  //!< [m/s] north-south: the plane change; east-west: the drift part D (no margin)
  double cycle = 0;    //!< [s] time since the previous event of its kind
};

struct StationKeepingPlan {
  double north_south_cycle = 0;       //!< [s] (+inf: no drift)
  double east_west_cycle = 0;         //!< [s]
  double longitude_acceleration = 0;  //!< [rad/s^2]
  double eccentricity_max = 0;        //!< the controlled radius used
  double drift_box = 0;               //!< [rad] Δλ - 2 e_max, the box's share for the longitude drift
  double max_inclination_rate = 0;    //!< [rad/s] over the mission
  std::vector<StationKeepingEvent> events;  //!< chronological; north-south first at equal times
};

// e_max as used: the given one, or a quarter of the longitude box.
double eccentricity_max(const StationKeepingSpec& spec);
// The manoeuvres over [0, lifetime]; cycles as given or from the box. The
// spec must be valid (MissionProfile's validate()).
StationKeepingPlan plan_station_keeping(const StationKeepingSpec& spec, double lifetime);
// ΔV of the eccentricity control over one east-west cycle at mass m [kg] (no margin). [m/s]
double eccentricity_delta_v(const StationKeepingSpec& spec, double mass, double cycle);

}  // namespace satlayout::propulsion
