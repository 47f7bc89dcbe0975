#pragma once
// Configuration design (SPEC §3.1): from the launcher, the tanks and the
// equipment list, the bus box, the central cylinder around the stacked
// tanks, the floors and their heights, the structure's parts and masses, the
// mass budget against the launcher's capacity and the analytic estimate of
// the first lateral and axial frequencies. Every derived number is kept with
// the rule that produced it (docs/bus-design.md).

#include "satlayout/bus/bus_spec.hpp"
#include "satlayout/bus/modal_estimate.hpp"
#include "satlayout/mass/part.hpp"

#include <string>
#include <vector>

namespace satlayout::bus {

struct DerivedNumber {
  std::string name;
  double value = 0;
  std::string unit;  // SI
  std::string rule;
};

struct FloorLevel {
  int number = 1;            // 1-based, 1 = base plate at the launcher interface
  double plate_z = 0;        //!< [m] H_j: bottom of the plate
  double face_z = 0;         //!< [m] H_j + D_t: the face the units stand on
  double clear_height = 0;   //!< [m] face to the next plate's bottom (or to the top deck)
  double area = 0;           //!< [m^2] S_floor: outline less the central hole
  std::string governed_by;   // the unit whose height set the spacing above this floor
};

struct TankPlacement {
  Tank tank;
  double length = 0;    //!< [m] end to end
  double center_z = 0;  //!< [m]
};

struct MassBudget {
  double structure = 0;    //!< [kg]
  double equipment = 0;    //!< [kg] floor and wall units
  double other = 0;        //!< [kg] harness, engine, antennas
  double arrays = 0;       //!< [kg]
  double tank_shells = 0;  //!< [kg]
  double dry = 0;          //!< [kg]
  double propellant = 0;   //!< [kg]
  double wet = 0;          //!< [kg]
  double capacity = 0;     //!< [kg]
  double margin = 0;       // (capacity - wet) / capacity
  double required_margin = 0;
};

struct BusConfiguration {
  double square_side = 0;  //!< [m] largest square section of the fairing
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  //!< [m] bus box along X, Y, Z
  Eigen::Vector2d floor_outline = Eigen::Vector2d::Zero();  //!< [m] usable floor (box less the walls)
  double cylinder_radius = 0;  //!< [m] outer radius of the central cylinder (the floors' keep-out)
  double stack_height = 0;     //!< [m] top of the tank stack above z = 0
  std::vector<FloorLevel> floors;
  std::vector<TankPlacement> tanks;
  std::vector<Part> structure_parts;  // walls, floors, deck, central cylinder
  MassBudget budget;
  ModalResult lateral, axial;
  std::vector<DerivedNumber> numbers;
};

// Throws InputError (exit 2) naming the rule when a unit is taller than
// every floor spacing, the tanks do not fit the fairing or the wet mass
// exceeds the launcher's capacity less its margin.
BusConfiguration design_configuration(const BusSpec& spec);

// Parts of the tanks: shells (always) and propellant (launch condition).
std::vector<Part> tank_parts(const BusConfiguration& config, bool with_propellant);
// At a propellant fill fraction in [0, 1] of every tank (1 = launch, 0 = empty).
std::vector<Part> tank_parts(const BusConfiguration& config, double fill);

// The two array wings in a condition.
std::vector<Part> array_parts(const BusSpec& spec, const BusConfiguration& config, bool deployed);

// Wall and deck units as parts.
std::vector<Part> wall_unit_parts(const BusSpec& spec);

}  // namespace satlayout::bus
