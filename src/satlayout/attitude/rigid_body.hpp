#pragma once
// Rigid-body attitude dynamics I ω̇ = T − ω × I ω with quaternion kinematics
// q̇ = ½ q ⊗ [0, ω] (scalar first, body to inertial), integrated by Boost.Odeint's
// classical fixed-step RK4 on a flat 7-array (no heap), the quaternion
// renormalised after every step.

#include "satlayout/core/quaternion.hpp"

#include <Eigen/Dense>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>

#include <array>

namespace satlayout::attitude {

// [qw, qx, qy, qz, wx, wy, wz]: attitude and body rates [rad/s].
using State = std::array<double, 7>;

inline Quaternion quaternion_of(const State& x) { return {x[0], x[1], x[2], x[3]}; }
inline Eigen::Vector3d rates_of(const State& x) { return {x[4], x[5], x[6]}; }
State make_state(const Quaternion& q, const Eigen::Vector3d& rates_B);

struct RigidBody {
  // inertia_C [kg*m^2] about the CoM, body axes; throws std::invalid_argument
  // unless symmetric positive definite.
  explicit RigidBody(const Eigen::Matrix3d& inertia_C);
  Eigen::Matrix3d inertia;
  Eigen::Matrix3d inertia_inverse;

  // dx/dt under the body torque T [N*m].
  void derivative(const State& x, const Eigen::Vector3d& torque_B, State& dxdt) const;
  Eigen::Vector3d angular_momentum_N(const State& x) const;  //!< [N*m*s] R(q) I ω
  double kinetic_energy(const State& x) const;               //!< [J] ½ ωᵀ I ω
};

void normalize_quaternion(State& x);

// One RK4 step of length dt from time t; torque(t, x) -> Eigen::Vector3d [N*m]
// is evaluated at the four RK4 stages (disturbances depend on attitude and time).
template <class TorqueFn>
void rk4_step(const RigidBody& body, State& x, double t, double dt, TorqueFn&& torque) {
  boost::numeric::odeint::runge_kutta4<State> stepper;
  stepper.do_step([&](const State& s, State& dsdt, double ts) { body.derivative(s, torque(ts, s), dsdt); }, x, t, dt);
  normalize_quaternion(x);
}

}  // namespace satlayout::attitude
