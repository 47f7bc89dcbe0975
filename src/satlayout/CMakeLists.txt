# One static library per folder, linked as a DAG in the order below:
#   core -> io -> mass -> {thrusters, layout} -> {attitude, thruster_design, bus, propulsion}
#        -> optimize -> report -> design (the pipeline) -> (apps)
# A folder may link only the folders before it, so an #include that points
# back up the chain fails to link; tests/architecture checks the include graph.
function(satlayout_add_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(satlayout_${name} STATIC ${ARG_SOURCES})
  target_include_directories(satlayout_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(satlayout_${name} PUBLIC ${ARG_DEPS} PRIVATE satlayout_flags ${ARG_PRIVATE_DEPS})
endfunction()

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(mass)
add_subdirectory(thrusters)
add_subdirectory(layout)
add_subdirectory(thruster_design)
add_subdirectory(attitude)
add_subdirectory(bus)
add_subdirectory(propulsion)
add_subdirectory(optimize)
add_subdirectory(report)
add_subdirectory(design)

# Everything, for the app, the tests and the benchmarks.
add_library(satlayout INTERFACE)
# propulsion sits beside attitude (rank 4); nothing above it links it yet.
target_link_libraries(satlayout INTERFACE satlayout_design satlayout_propulsion)
