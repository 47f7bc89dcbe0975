#pragma once
// The bus configuration problem as data (SPEC §3.1, §3.2, §3.5): the
// launcher and its fairing, the propellant tanks, the equipment list (floor
// units to be laid out, wall and deck units at given places), other masses,
// the solar arrays in their two conditions, the structure's areal masses and
// the rules of the primary and detail layouts. Plain structs filled by
// bus_spec_reader; validate() checks what any builder must respect.

#include "satlayout/core/enum_names.hpp"
#include "satlayout/core/error.hpp"
#include "satlayout/layout/layout_spec.hpp"
#include "satlayout/layout/optimizer_settings.hpp"
#include "satlayout/mass/part.hpp"

#include <Eigen/Dense>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace satlayout::bus {

// A design that cannot be made (no admissible floor assignment, no exactly
// feasible detail layout after the retries): exit status 3.
class InfeasibleDesign : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Fairing {
  double usable_diameter = 0;  //!< [m] static envelope of the cylindrical section
  double cylinder_height = 0;  //!< [m] from the separation plane (z = 0) to the start of the cone
  double total_height = 0;     //!< [m] from the separation plane to the cone's tip
};

struct Launcher {
  std::string name;
  Fairing fairing;
  double capacity = 0;        //!< [kg] to GTO
  double mass_margin = 0;     // fraction of the capacity kept in reserve
  double min_lateral_hz = 0;  //!< [Hz] first lateral mode must exceed it
  double min_axial_hz = 0;    //!< [Hz] first axial mode must exceed it
  SourceLocation where_capacity, where_fairing;
};

// Propellant tank on the central axis: a cylinder with hemispherical ends of
// the given radius, stacked from the bottom in the order listed.
struct Tank {
  std::string name;
  double volume = 0;           //!< [m^3]
  double propellant_mass = 0;  //!< [kg] (given, or density * volume)
  double shell_mass = 0;       //!< [kg]
  double radius = 0;           //!< [m]
  SourceLocation where;
};

enum class Mount { floor, wall };
inline constexpr EnumNames<Mount, 2> kMountNames{"mount", {{{Mount::floor, "floor"}, {Mount::wall, "wall"}}}};
constexpr const auto& enum_names(Mount) { return kMountNames; }

// One unit of the equipment list (counts already expanded: PWB -> PWB1, PWB2).
struct Equipment {
  std::string name;
  std::string subsystem;  // payload, power, ttc, obdh, aocs, propulsion, ... (pins act on it)
  layout::ComponentShape shape = layout::ComponentShape::box;
  bool point = false;                               // a wall unit without size (thruster)
  Eigen::Vector3d size = Eigen::Vector3d::Zero();   //!< [m] box a, b, h
  double radius = 0, height = 0;                    //!< [m] cylinder
  double mass = 0;                                  //!< [kg]
  Mount mount = Mount::floor;
  int floor = 0;                                    // 1-based pin given on the unit; 0: none
  Eigen::Vector3d position_B = Eigen::Vector3d::Zero();  //!< [m] CoM of a wall unit
  SourceLocation where;

  double part_height() const { return shape == layout::ComponentShape::box ? size.z() : height; }
  double footprint_area() const;  //!< [m^2] s_i of eq. 3
};

// Two wings on the ±Y (north/south) walls.
struct ArrayWing {
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  //!< [m] along body X, Y, Z
  double offset = 0;  //!< [m] from the wall to the wing's centre along ±Y
  double center_z = 0;  //!< [m]
};
struct SolarArrays {
  double mass = 0;  //!< [kg] both wings
  ArrayWing stowed, deployed;
};

struct Structure {
  double wall_areal_mass = 0;      //!< [kg/m^2] four side walls
  double floor_areal_mass = 0;     //!< [kg/m^2] each floor (less the central hole)
  double deck_areal_mass = 0;      //!< [kg/m^2] top (Earth) deck
  double cylinder_areal_mass = 0;  //!< [kg/m^2] central cylinder
  double plate_thickness = 0;      //!< [m] D_t of eq. 5
  double wall_thickness = 0;       //!< [m] the floor outline is the box less two walls
  double cylinder_thickness = 0;   //!< [m] smeared wall thickness of the central cylinder
  double young_modulus = 0;        //!< [Pa] of the smeared central-cylinder wall
};

struct BusSizing {
  int floors = 3;
  Eigen::Vector2d stowed_clearance = Eigen::Vector2d::Zero();  //!< [m] per side, ±X walls and ±Y walls
  double part_clearance = 0;  //!< [m] above the tallest pinned part of a floor
  double height_step = 0;     //!< [m] floor heights and the bus height are rounded up to it
  double tank_clearance = 0;  //!< [m] radial, tank to central cylinder
  double tank_gap = 0;        //!< [m] between stacked tanks and above the base plate
};

struct Pin {
  std::string subsystem;
  int floor = 0;  // 1-based
};

enum class AssignmentMethod { milp, pso };
inline constexpr EnumNames<AssignmentMethod, 2> kAssignmentMethodNames{
    "assignment method", {{{AssignmentMethod::milp, "milp"}, {AssignmentMethod::pso, "pso"}}}};
constexpr const auto& enum_names(AssignmentMethod) { return kAssignmentMethodNames; }

// A published study the input reproduces (`reference:` in the bus design
// file): its values are printed beside the design's only when it is named.
enum class ReferenceStudy { none, study_l };
inline constexpr EnumNames<ReferenceStudy, 2> kReferenceStudyNames{
    "reference study", {{{ReferenceStudy::none, "none"}, {ReferenceStudy::study_l, "study_l"}}}};
constexpr const auto& enum_names(ReferenceStudy) { return kReferenceStudyNames; }

struct PrimaryLayoutRules {
  double expected_com_z = 0;  //!< [m] z_e of eq. 2 (launch condition)
  double gamma0 = 0;          // γ0 of eq. 7: admission S_j <= γ S_floor, γ in [γ0, γ0 + 0.2]
  double gamma_step = 0.05;   // how much a floor's γ drops when its detail layout fails
  int retries = 4;            // at most this many re-assignments
  std::vector<Pin> pins;
  AssignmentMethod method = AssignmentMethod::milp;
  int pso_generations = 200;
  int pso_population = 40;
};

struct BusSpec {
  std::string source;
  // The text it was read from (read_bus_spec_text/_file; empty when built in
  // code): the design section of a result carries it, so `layout check`
  // recomputes the section's claims from the same input.
  std::string input_text;
  std::string description;
  ReferenceStudy reference = ReferenceStudy::none;
  Launcher launcher;
  std::vector<Tank> tanks;
  std::vector<Equipment> equipment;
  std::vector<Part> other_masses;  // harness, engine, antennas: both conditions
  SolarArrays arrays;
  Structure structure;
  BusSizing sizing;
  PrimaryLayoutRules primary;
  // Detail-layout rules in the layout input form (names of floor units).
  std::vector<layout::PairRule> near, far;  // indices into `equipment`
  std::vector<layout::WallRule> near_wall;
  Eigen::Vector2d com_tolerance = Eigen::Vector2d::Zero();  //!< [m] δx, δy
  layout::StabilityRule stability;                           // g7-g11 as constraints (optional)
  double circle_accuracy = layout::LayoutSpec{}.circle_accuracy;  //!< [m] of the detail layout (LayoutSpec's)
  // Of the detail layout's algorithm. Its `runs` is never auto here (the
  // runs of an attempt are counted before the floors are assigned): 1
  // unless the file or --runs says otherwise.
  layout::OptimizerSettings settings = [] {
    layout::OptimizerSettings s;
    s.runs = 1;
    return s;
  }();
};

// The floor a unit is pinned to (its own `floor`, else its subsystem's pin),
// 1-based; 0 when free.
int pinned_floor(const BusSpec& spec, const Equipment& unit);

// Throws InputError naming the value and the rule.
void validate(const BusSpec& spec);

}  // namespace satlayout::bus
