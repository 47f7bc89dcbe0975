// Rigid body: RK4 against Odeint, torque-free invariants, the analytic angle
// under a constant torque.
#include "satlayout/attitude/attitude_error.hpp"
#include "satlayout/attitude/rigid_body.hpp"
#include "satlayout/attitude/simulation.hpp"

#include <gtest/gtest.h>

#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>

#include "attitude_test_support.hpp"

using namespace satlayout;
using namespace satlayout::attitude;

namespace {
const Eigen::Matrix3d kStudyTInertia = Eigen::Vector3d(1218.6, 442.2, 1429.4).asDiagonal();
}

TEST(RigidBody, StepMatchesOdeintOnTheRawDerivative) {
  // rk4_step is Odeint's RK4 plus renormalisation: on a unit state the two agree to round-off.
  const RigidBody body(kStudyTInertia);
  State x = make_state(axis_angle(Eigen::Vector3d(1, 1, 0), 0.3), Eigen::Vector3d(0.02, -0.05, 0.03));
  State y = x;
  const Eigen::Vector3d torque(0.5, -1, 2);
  rk4_step(body, x, 0, 0.2, [&](double, const State&) { return torque; });
  boost::numeric::odeint::runge_kutta4<State> rk;
  rk.do_step([&](const State& s, State& d, double) { body.derivative(s, torque, d); }, y, 0.0, 0.2);
  for (int k = 0; k < 7; ++k) EXPECT_NEAR(x[k], y[k], 1e-13) << k;
}

TEST(RigidBody, TorqueFreeMotionConservesMomentumAndEnergy) {
  // Tumbling study T satellite, 1000 s, controller none: |ΔH_N|/|H| and ΔT/T below 1e-9.
  const auto config = attitude_testing::study_t_reference();
  const auto m = attitude_testing::free_motion(Eigen::Vector3d(0.03, -0.05, 0.02), 1000, 0.02);
  const auto plant = nominal_plant(config, m);
  const auto r = simulate(config, m, plant);
  const RigidBody body(plant.inertia_C);
  const State x0 = make_state(identity_quaternion(), m.initial_rates_B);
  const Eigen::Vector3d H0 = body.angular_momentum_N(x0), H1 = body.angular_momentum_N(r.final_state);
  EXPECT_NEAR(r.simulated_time, 1000, 1e-9);
  EXPECT_LE((H1 - H0).norm() / H0.norm(), 1e-9);
  EXPECT_LE(std::abs(body.kinetic_energy(r.final_state) - body.kinetic_energy(x0)) / body.kinetic_energy(x0), 1e-9);
  // The motion is a real tumble, not a rest: the attitude moved far.
  EXPECT_GT(error_angle(identity_quaternion(), quaternion_of(r.final_state)), 0.5);
  EXPECT_EQ(r.pulses, 0);
}

TEST(RigidBody, ConstantTorqueAboutAPrincipalAxisGivesTheAnalyticAngle) {
  // From rest, T about Z: θ = T t² / (2 Izz), ω = T t / Izz.
  const auto config = attitude_testing::study_t_reference();
  auto m = attitude_testing::free_motion(Eigen::Vector3d::Zero(), 60, 0.2);
  m.disturbances.constant_torque_B = Eigen::Vector3d(0, 0, 2.0);
  const auto r = simulate(config, m, nominal_plant(config, m));
  const double Izz = 1429.4, t = 60;
  const double theta = 2.0 * t * t / (2 * Izz);
  const Quaternion q = quaternion_of(r.final_state);
  EXPECT_NEAR(2 * std::atan2(q[3], q[0]), theta, 1e-9);
  EXPECT_NEAR(std::hypot(q[1], q[2]), 0, 1e-15);
  EXPECT_NEAR(r.final_state[6], 2.0 * t / Izz, 1e-12);
  // The quaternion itself, not only its angle: q = (cos θ/2, 0, 0, sin θ/2).
  EXPECT_NEAR(q[0], std::cos(theta / 2), 1e-9);
  EXPECT_NEAR(q[3], std::sin(theta / 2), 1e-9);
  // Every recorded row follows the parabola, through angles where a small-angle
  // shortcut (sin θ/2 ≈ θ/2) would be off by far more than the tolerance.
  ASSERT_EQ(r.time.size(), r.state.size());
  ASSERT_GT(r.time.size(), 100u);
  double largest = 0;
  for (std::size_t k = 0; k < r.time.size(); ++k) {
    const double tk = r.time[k], expected = 2.0 * tk * tk / (2 * Izz);
    const Quaternion qk = quaternion_of(r.state[k]);
    EXPECT_NEAR(2 * std::atan2(qk[3], qk[0]), expected, 1e-9) << "t = " << tk;
    EXPECT_NEAR(r.state[k][6], 2.0 * tk / Izz, 1e-12) << "t = " << tk;
    largest = std::max(largest, error_angle(identity_quaternion(), qk));
  }
  EXPECT_NEAR(r.time.back(), t, 1e-9);
  EXPECT_NEAR(largest, theta, 1e-9);  // the rotation from the start reached the full angle (θ < π)
}
