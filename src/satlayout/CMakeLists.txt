# One static library per folder, linked as a DAG in the order below:
#   core -> io -> mass -> {thrusters, layout} -> {attitude, thruster_design, bus, propulsion, thermal, harness}
#        -> optimize -> report -> api (one typed call per capability) -> design (the pipeline) -> (apps)
# A folder may link only the folders before it, so an #include that points
# back up the chain fails to link; tests/architecture checks the include graph.
# Every layer is installed and exported as satlayout::<name> (docs/install.md).
function(satlayout_add_layer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(satlayout_${name} STATIC ${ARG_SOURCES})
  add_library(satlayout::${name} ALIAS satlayout_${name})
  set_target_properties(satlayout_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(satlayout_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(satlayout_${name} PUBLIC ${ARG_DEPS} PRIVATE satlayout_flags ${ARG_PRIVATE_DEPS})
  install(TARGETS satlayout_${name} EXPORT satlayoutTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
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
add_subdirectory(thermal)
add_subdirectory(harness)
add_subdirectory(optimize)
add_subdirectory(report)
add_subdirectory(api)
add_subdirectory(design)

# Everything, for the app, the tests, the benchmarks and installed users
# (satlayout::satlayout, the same name in-tree and installed).
add_library(satlayout INTERFACE)
add_library(satlayout::satlayout ALIAS satlayout)
# propulsion sits beside attitude (rank 4); nothing above it links it yet.
target_link_libraries(satlayout INTERFACE satlayout_design satlayout_propulsion)
install(TARGETS satlayout EXPORT satlayoutTargets)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/satlayout
        FILES_MATCHING PATTERN "*.hpp" PATTERN "internal" EXCLUDE)  # internal/: not the interface (docs/architecture.md)
