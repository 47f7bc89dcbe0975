#pragma once
// The detail-layout problem as data (SPEC §3.3): design domains (faces of the
// floors), components to place, fixed masses, constraints, objective and the
// accuracy of its model and of its exact check. Plain structs, filled by
// layout_spec_reader and read by the problem (layout_problem), the optimiser
// and the verifier. The settings of the algorithm that solves it are apart
// (optimizer_settings.hpp).

#include "satlayout/core/enum_names.hpp"
#include "satlayout/layout/shapes2d.hpp"
#include "satlayout/mass/part.hpp"

#include <Eigen/Dense>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace satlayout::layout {

enum class ComponentShape { box, cylinder };
inline constexpr EnumNames<ComponentShape, 2> kComponentShapeNames{
    "component shape", {{{ComponentShape::box, "box"}, {ComponentShape::cylinder, "cylinder"}}}};
constexpr const auto& enum_names(ComponentShape) { return kComponentShapeNames; }
enum class RotationMode {
  fixed,   // keeps angle_rad
  free,    // any angle about Z (a continuous variable)
  steps90  // multiples of 90 deg from angle_rad (a discrete variable)
};
inline constexpr EnumNames<RotationMode, 3> kRotationModeNames{
    "rotation mode",
    {{{RotationMode::fixed, "fixed"}, {RotationMode::free, "free"}, {RotationMode::steps90, "steps90"}}}};
constexpr const auto& enum_names(RotationMode) { return kRotationModeNames; }

struct Component {
  std::string name;
  ComponentShape shape = ComponentShape::box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  //!< [m] box a (x), b (y), h (z) in part axes
  double radius = 0;                               //!< [m] cylinder
  double height = 0;                               //!< [m] cylinder (a box's is size.z)
  double mass = 0;                                 //!< [kg]
  std::size_t domain = 0;                          // index into LayoutSpec::domains
  bool position_fixed = false;
  bool has_position = false;                       // xy given (start point, or the fixed pose)
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();    //!< [m] CoM in the face plane (body X, Y)
  RotationMode rotation = RotationMode::fixed;
  double angle_rad = 0;                            //!< [rad] about Z: fixed, start, or step origin

  double part_height() const { return shape == ComponentShape::box ? size.z() : height; }
};

// Centre distance rule between two components (SPEC eq. 13, 14, 18).
struct PairRule {
  std::size_t a = 0, b = 0;
  double distance = 0;  //!< [m] near: ΔL <= distance; far: ΔL >= distance
};

// Walls of a face's outline: the four sides of a rectangle (in the
// rectangle's own axes) or the circle itself.
enum class Wall { plus_x, minus_x, plus_y, minus_y, outline };
inline constexpr EnumNames<Wall, 5> kWallNames{
    "wall",
    {{{Wall::plus_x, "+x"}, {Wall::minus_x, "-x"}, {Wall::plus_y, "+y"}, {Wall::minus_y, "-y"}, {Wall::outline, "outline"}}}};
constexpr const auto& enum_names(Wall) { return kWallNames; }

// Distance from a component's centre to a wall <= distance.
struct WallRule {
  std::size_t component = 0;
  Wall wall = Wall::outline;
  double distance = 0;  //!< [m]
};

struct ComBox {
  bool enabled = false;
  Eigen::Vector2d expected = Eigen::Vector2d::Zero();   //!< [m] x_e, y_e
  Eigen::Vector2d tolerance = Eigen::Vector2d::Zero();  //!< [m] δx, δy
};

struct InertiaAngleRule {
  bool enabled = false;
  double max_rad = 0;  //!< [rad] for every body axis
};

// Passive-stability inequalities (SPEC §3.3, study L eq. 15-17). Region A
// uses g7 with eq. 16's g8-g10, region B g7 with eq. 17's g8-g11.
enum class StabilityRegion { none, a, b };
inline constexpr EnumNames<StabilityRegion, 3> kStabilityRegionNames{
    "stability region", {{{StabilityRegion::none, "none"}, {StabilityRegion::a, "A"}, {StabilityRegion::b, "B"}}}};
constexpr const auto& enum_names(StabilityRegion) { return kStabilityRegionNames; }
struct StabilityRule {
  StabilityRegion region = StabilityRegion::none;
  std::array<bool, 5> include{true, true, true, true, true};  // g7 .. g11
};

// f = w_products (|Ixy| + |Iyz| + |Izx|) + w_moments (Ix + Iy + Iz).
struct Objective {
  double w_products = 1;
  double w_moments = 0;
};

struct LayoutSpec {
  std::string source;  // file it was read from
  std::string description;
  std::vector<Domain> domains;
  std::vector<Component> components;
  std::vector<Part> fixed_parts;
  std::vector<PairRule> near;
  std::vector<PairRule> far;
  std::vector<WallRule> near_wall;
  ComBox com;
  InertiaAngleRule inertia_angle;
  StabilityRule stability;
  Objective objective;
  // The two entries of the file's `optimizer:` block that belong to the
  // problem (the rest are the algorithm's: optimizer_settings.hpp).
  double circle_accuracy = 0.005;  //!< [m] largest distance the smooth model's circles bulge beyond a box
  double tolerance = 1e-6;         //!< [m] overlap depth / containment excess accepted by the exact check
};

// The problem's rules, whoever built it (InputError naming the field as a key
// path of the input form, its value and the rule): at least one domain and
// one component; unique face and component names, faces usable as file
// names; positive sizes, masses and outline dimensions; component faces and
// rule indices in range; a fixed component has a position; pairs of two
// different components with positive distances; near-wall rules whose wall
// exists on the part's face; non-negative CoM tolerances; an inertia-angle
// limit in (0, 45) deg; g11 only in region B; non-negative objective weights
// with a positive sum; a positive circle accuracy and a non-negative
// tolerance; no fixed part named like a component. The reader calls it.
void validate(const LayoutSpec& spec);

// A pose for every component: q[3i] = x, q[3i+1] = y [m], q[3i+2] = angle [rad].
using Pose = std::vector<double>;

// Exchanges the positions (x, y) of components i and j; each keeps its angle.
inline void swap_positions(Pose& q, std::size_t i, std::size_t j) {
  std::swap(q[3 * i], q[3 * j]);
  std::swap(q[3 * i + 1], q[3 * j + 1]);
}

// The poses written in the spec (components without a position at 0, 0).
Pose spec_pose(const LayoutSpec& spec);

// Height of a component's CoM: on its face, standing on or hanging below it.
double component_z(const LayoutSpec& spec, std::size_t i);

// The component as a rigid part at pose (x, y, angle).
Part component_part(const LayoutSpec& spec, std::size_t i, double x, double y, double angle);

// Its exact footprint on the face.
Footprint component_footprint(const Component& c, double x, double y, double angle);

// Every component (at `pose`) and every fixed part.
std::vector<Part> all_parts(const LayoutSpec& spec, const Pose& pose);


}  // namespace satlayout::layout
