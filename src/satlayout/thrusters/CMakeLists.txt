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

# Qhull (Debian libqhull-dev, reentrant C API) gives the independent convex
# hull of the attainable moment set in capability.cpp. A plain library path
# (not Debian's Qhull:: imported targets, which find_package would make local
# to this folder) is what the static satlayout passes on to its consumers.
find_path(QHULL_R_INCLUDE_DIR libqhull_r/libqhull_r.h REQUIRED)
find_library(QHULL_R_LIBRARY NAMES qhull_r REQUIRED)
target_include_directories(satlayout_thrusters SYSTEM PRIVATE ${QHULL_R_INCLUDE_DIR})
target_link_libraries(satlayout_thrusters PRIVATE ${QHULL_R_LIBRARY})
target_link_libraries(satlayout_thrusters PRIVATE PkgConfig::CLP)
