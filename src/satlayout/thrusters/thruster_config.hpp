#pragma once
// The thruster-configuration model (SPEC §2.1): thrusters on a box body,
// the CoM (or CoMs) about which torques are taken, appendages the plumes must
// miss, and the control loop's period and gain.

#include "satlayout/core/enum_names.hpp"
#include "satlayout/core/validation.hpp"
#include "satlayout/mass/mass_properties.hpp"

#include <Eigen/Dense>

#include <optional>
#include <string>
#include <vector>

namespace satlayout::thrusters {

struct Thruster {
  std::string name;
  Eigen::Vector3d position_B = Eigen::Vector3d::Zero();   //!< [m] body frame
  Eigen::Vector3d direction_B = Eigen::Vector3d::UnitX(); //!< unit; the force on the body (exhaust leaves along -d)
  double max_thrust = 0;    //!< [N]
  double isp = 0;           //!< [N*s/kg]
  double min_on_time = 0;   //!< [s]

  double mass_flow() const { return max_thrust / isp; }  //!< [kg/s] at full thrust
};

// A flat appendage (solar array wing, antenna reflector) as a rectangle:
// centre plus two half-edge vectors in the body frame.
struct Appendage {
  std::string name;
  Eigen::Vector3d center_B = Eigen::Vector3d::Zero();  //!< [m]
  Eigen::Vector3d half_edge_u_B = Eigen::Vector3d::UnitX();  //!< [m]
  Eigen::Vector3d half_edge_v_B = Eigen::Vector3d::UnitZ();  //!< [m]
};

// Where the body frame's origin sits (SPEC §0); every input file states it.
enum class FrameOrigin {
  body_centre,       //!< geometric centre of the body box (study T)
  interface_centre,  //!< centre of the launcher-interface cross-section, box spans z in [0, size_z] (study L)
};
inline constexpr EnumNames<FrameOrigin, 2> kFrameOriginNames{
    "frame origin", {{{FrameOrigin::body_centre, "body_centre"}, {FrameOrigin::interface_centre, "interface_centre"}}}};
constexpr const auto& enum_names(FrameOrigin) { return kFrameOriginNames; }

// Largest thruster count the allocation kernels handle (fixed-size storage,
// no heap allocation in the allocation loop).
inline constexpr int kMaxThrusters = 32;

// The shortest control period t_s a model accepts [s]: thruster valves
// switch in milliseconds (docs/hardening.md, "Bounded work").
inline constexpr double kMinControlPeriod = 1e-3;
// The range of an attitude controller's proportional gain K [N*m/rad] (and of
// a derivative gain K_d [N*m*s/rad] at the top): from a small probe to a
// space station; 1/K appears in e_min, so K is never near zero.
inline constexpr double kMinGain = 1e-6;
inline constexpr double kMaxGain = 1e12;

struct ThrusterConfig {
  std::string name;
  std::string source;  //!< where the configuration comes from (free text)
  FrameOrigin frame_origin = FrameOrigin::body_centre;
  Eigen::Vector3d body_size = Eigen::Vector3d::Constant(2.0);     //!< [m] box edges along x, y, z
  Eigen::Vector3d body_center_B = Eigen::Vector3d::Zero();        //!< [m] geometric centre of the box
  std::vector<Eigen::Vector3d> com_B{Eigen::Vector3d::Zero()};     //!< [m] CoMs to analyse (first is nominal)
  std::vector<Thruster> thrusters;
  std::vector<Appendage> appendages;
  double plume_half_angle = 0;  //!< [rad] exhaust cone half-angle psi
  double control_period = 0.2;  //!< [s] t_s
  double gain = 600;            //!< [N*m/rad] controller proportional gain K
  // Mass, CoM and inertia about the CoM of the whole satellite, for the
  // closed-loop simulation (optional `mass_properties` block; its CoM is com_B[0]).
  std::optional<MassProperties> mass_properties;
};

// How far a thruster may sit outside the body box before it is an error:
// mounting brackets and nozzle throats stand a little proud of the panels. [m]
inline constexpr double kBoxTolerance = 0.01;

// The model's rules (one InputError naming field, value and rule of every
// rule broken): 1 to
// kMaxThrusters thrusters with unique non-empty names, each inside the body
// box (within kBoxTolerance), a unit direction, positive thrust and Isp, a
// non-negative minimum on-time; positive body edges; at least one CoM; a
// plume half-angle in [0, 90) deg; positive control period and gain;
// appendages with unique names and two non-parallel, non-zero half edges.
// The reader calls it; so must code that builds a configuration.
void validate(const ThrusterConfig& config);
// The rules on everything but the thruster list (body, CoM, plume, control,
// appendages): what a thruster design file checks up front, before any
// thruster exists.
void validate_shared_blocks(const ThrusterConfig& config, Violations& v);


// How far a CoM may lie outside the body box [m]: the bus carries most of
// the mass, so a CoM beyond this is an input mistake (a unit slip, a wrong
// frame origin), not a design.
inline constexpr double kMaxComOutsideBody = 1.0;

// Distance from the point to the body box [m], 0 inside.
double distance_outside_body(const ThrusterConfig& config, const Eigen::Vector3d& point_B);
// The rule a CoM breaks (as a message), or nullopt when it lies within
// kMaxComOutsideBody of the body box. The reader applies it to every CoM.
std::optional<std::string> com_rule_violation(const ThrusterConfig& config, const Eigen::Vector3d& com_B);

// A = [(r_i - c) x d_i], 3 x n, N*m per N.
Eigen::Matrix3Xd torque_matrix(const ThrusterConfig& config, const Eigen::Vector3d& com_B);
// D = [d_1 ... d_n], 3 x n.
Eigen::Matrix3Xd force_matrix(const ThrusterConfig& config);
// F_max per thruster, n.
Eigen::VectorXd max_thrusts(const ThrusterConfig& config);

}  // namespace satlayout::thrusters
