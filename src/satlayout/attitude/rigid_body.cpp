#include "satlayout/attitude/rigid_body.hpp"

#include <cmath>
#include <stdexcept>

namespace satlayout::attitude {

State make_state(const Quaternion& q, const Eigen::Vector3d& w) {
  State x{q[0], q[1], q[2], q[3], w.x(), w.y(), w.z()};
  normalize_quaternion(x);
  return x;
}

RigidBody::RigidBody(const Eigen::Matrix3d& inertia_C) : inertia(inertia_C) {
  if (!inertia_C.allFinite() || (inertia_C - inertia_C.transpose()).cwiseAbs().maxCoeff() > 1e-9 * inertia_C.norm())
    throw std::invalid_argument("rigid body: the inertia tensor must be finite and symmetric");
  const Eigen::LLT<Eigen::Matrix3d> llt(inertia_C);
  if (llt.info() != Eigen::Success) throw std::invalid_argument("rigid body: the inertia tensor must be positive definite");
  inertia_inverse = llt.solve(Eigen::Matrix3d::Identity());
}

void RigidBody::derivative(const State& x, const Eigen::Vector3d& torque_B, State& dxdt) const {
  const double w = x[0], qx = x[1], qy = x[2], qz = x[3];
  const Eigen::Vector3d omega(x[4], x[5], x[6]);
  // q̇ = ½ q ⊗ [0, ω]
  dxdt[0] = 0.5 * (-qx * omega.x() - qy * omega.y() - qz * omega.z());
  dxdt[1] = 0.5 * (w * omega.x() + qy * omega.z() - qz * omega.y());
  dxdt[2] = 0.5 * (w * omega.y() - qx * omega.z() + qz * omega.x());
  dxdt[3] = 0.5 * (w * omega.z() + qx * omega.y() - qy * omega.x());
  const Eigen::Vector3d wdot = inertia_inverse * (torque_B - omega.cross(inertia * omega));
  dxdt[4] = wdot.x();
  dxdt[5] = wdot.y();
  dxdt[6] = wdot.z();
}

Eigen::Vector3d RigidBody::angular_momentum_N(const State& x) const {
  return rotation_matrix(quaternion_of(x)) * (inertia * rates_of(x));
}

double RigidBody::kinetic_energy(const State& x) const {
  const Eigen::Vector3d w = rates_of(x);
  return 0.5 * w.dot(inertia * w);
}

void normalize_quaternion(State& x) {
  const double n = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3]);
  for (int k = 0; k < 4; ++k) x[static_cast<std::size_t>(k)] /= n;
}

}  // namespace satlayout::attitude
