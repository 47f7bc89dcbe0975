satlayout_add_test(thruster_config_test thruster_config_test.cpp)
satlayout_add_test(redistributed_allocator_test redistributed_allocator_test.cpp)
satlayout_add_test(lp_allocator_test lp_allocator_test.cpp)
# Clp is the independent LP reference for the maximum torque along a direction.
satlayout_add_test(capability_test capability_test.cpp LIBS PkgConfig::CLP)
satlayout_add_test(thruster_svg_test thruster_svg_test.cpp)
satlayout_add_test(firing_test firing_test.cpp)
