# The library: every subsystem folder adds its own sources to this target.
add_library(satlayout STATIC)
target_include_directories(satlayout PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(satlayout
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE satlayout_flags yaml-cpp)
target_compile_definitions(satlayout PUBLIC SATLAYOUT_VERSION="${PROJECT_VERSION}")

add_subdirectory(core)
add_subdirectory(mass)
add_subdirectory(io)
add_subdirectory(thrusters)
add_subdirectory(layout)
add_subdirectory(optimize)
