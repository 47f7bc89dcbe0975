satlayout_add_layer(thrusters
  SOURCES
  allocation.cpp
  allocation_simplex.cpp
  bounded_least_squares.cpp
  firing.cpp
  clp_allocation_lp.cpp
  clp_force_torque_lp.cpp
  force_torque_allocation.cpp
  lp_allocator.cpp
  pinv_allocator.cpp
  redistributed_allocator.cpp
  small_linear_algebra.cpp
  thruster_config.cpp
  thruster_analysis.cpp
  thruster_reader.cpp
  capability.cpp
  DEPS satlayout_mass)

target_link_libraries(satlayout_thrusters PRIVATE PkgConfig::CLP)
