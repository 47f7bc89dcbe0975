target_sources(satlayout PRIVATE
  allocation.cpp
  allocation_simplex.cpp
  bounded_least_squares.cpp
  clp_allocation_lp.cpp
  lp_allocator.cpp
  pinv_allocator.cpp
  redistributed_allocator.cpp
  small_linear_algebra.cpp
  thruster_config.cpp
  thruster_reader.cpp
)
target_link_libraries(satlayout PRIVATE PkgConfig::CLP)
