# Closed-loop attitude simulation of a thruster configuration (SPEC §2.7):
# rigid body + RK4 (Boost.Odeint), PD control through thrusters/ allocation
# and firing, GEO disturbances, manoeuvres, Monte Carlo on TBB.
# GLOBAL: the static library passes TBB::tbb on to every program that links it.
find_package(TBB REQUIRED GLOBAL)
satlayout_add_layer(attitude
  SOURCES attitude_error.cpp rigid_body.cpp environment.cpp maneuver.cpp maneuver_reader.cpp simulation.cpp monte_carlo.cpp
  DEPS satlayout_thrusters
  PRIVATE_DEPS TBB::tbb)
