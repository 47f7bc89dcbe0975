# Replaces the global operator new to count its calls (support/heap_counter.hpp),
# once per program: linked only into the tests that prove a loop does not allocate.
add_library(satlayout_test_heap_counter OBJECT support/heap_counter.cpp)
target_link_libraries(satlayout_test_heap_counter PRIVATE satlayout_flags)

# The attainable moment set by an independent route (Qhull, Debian
# libqhull-dev, reentrant C API), for the capability tests only.
find_path(QHULL_R_INCLUDE_DIR libqhull_r/libqhull_r.h REQUIRED)
find_library(QHULL_R_LIBRARY NAMES qhull_r REQUIRED)
add_library(satlayout_test_ams_hull STATIC support/ams_hull.cpp)
target_include_directories(satlayout_test_ams_hull PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(satlayout_test_ams_hull SYSTEM PRIVATE ${QHULL_R_INCLUDE_DIR})
target_link_libraries(satlayout_test_ams_hull PUBLIC Eigen3::Eigen PRIVATE satlayout_flags ${QHULL_R_LIBRARY})

# Brute-force references of the tests (not part of the library).
add_library(satlayout_test_support STATIC support/assignment_enumeration.cpp)
target_include_directories(satlayout_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(satlayout_test_support PUBLIC satlayout PRIVATE satlayout_flags)

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(mass)
add_subdirectory(thrusters)
add_subdirectory(layout)
add_subdirectory(thruster_design)
add_subdirectory(attitude)
add_subdirectory(bus)
add_subdirectory(propulsion)
add_subdirectory(thermal)
add_subdirectory(harness)
add_subdirectory(optimize)
add_subdirectory(report)
add_subdirectory(api)
add_subdirectory(design)
add_subdirectory(cli)
add_subdirectory(bad_inputs)
add_subdirectory(schema)
add_subdirectory(fuzz)
add_subdirectory(tools)
add_subdirectory(architecture)
add_subdirectory(install)
