# The installed package, as a user gets it (issue 34, item 3): install the
# build tree into a fresh prefix, configure and build tests/install/consumer
# against that prefix alone, run it, and compare its numbers with the
# installed CLI's JSON for the same files.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -P install_and_build_consumer.cmake
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "install test: ${var} is not set")
  endif()
endforeach()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install test: `${ARGN}` failed (${rc}):\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
foreach(f include/satlayout/mass/mass_properties.hpp lib/cmake/satlayout/satlayoutConfig.cmake
          lib/cmake/satlayout/satlayoutConfigVersion.cmake bin/satlayout)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "install test: ${prefix}/${f} was not installed")
  endif()
endforeach()
# Test-only code stays out of the installed headers.
file(GLOB_RECURSE installed_headers "${prefix}/include/*.hpp")
foreach(h ${installed_headers})
  file(STRINGS "${h}" hits REGEX "ams_volume_by_hull|enumerate_assignments")
  if(hits)
    message(FATAL_ERROR "install test: test-only code in the installed header ${h}: ${hits}")
  endif()
endforeach()

# The consumer sees the prefix only: no path into this source or build tree.
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/install/consumer" -B "${WORK_DIR}/consumer"
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
run(${CMAKE_COMMAND} --build "${WORK_DIR}/consumer" -j2)

set(parts "${SOURCE_DIR}/examples/parts/geo-bus.yaml")
set(thrusters "${SOURCE_DIR}/examples/thrusters/reference-6.yaml")
run("${WORK_DIR}/consumer/consumer" "${parts}" "${thrusters}")
set(consumer_output "${run_output}")
run("${prefix}/bin/satlayout" massprops "${parts}")
set(massprops "${run_output}")
run("${prefix}/bin/satlayout" thrusters analyze "${thrusters}")
set(analysis "${run_output}")

function(consumer_value key out)
  string(REGEX MATCH "${key} ([^\n]+)" m "${consumer_output}")
  if(NOT m)
    message(FATAL_ERROR "install test: the consumer printed no ${key}:\n${consumer_output}")
  endif()
  set(${out} "${CMAKE_MATCH_1}" PARENT_SCOPE)
endfunction()
function(expect_equal what a b)
  # Both are printed with 17 significant digits or as JSON's shortest form:
  # compare as numbers through a relative difference of 1e-15.
  if(NOT "${a}" STREQUAL "${b}")
    execute_process(COMMAND python3 -c "import sys; a, b = float(sys.argv[1]), float(sys.argv[2]); sys.exit(0 if abs(a - b) <= 1e-15 * max(abs(a), abs(b)) else 1)" "${a}" "${b}"
                    RESULT_VARIABLE same)
    if(NOT same EQUAL 0)
      message(FATAL_ERROR "install test: ${what}: consumer ${a}, CLI ${b}")
    endif()
  endif()
endfunction()

consumer_value(mass c_mass)
string(JSON j_mass GET "${massprops}" mass)
expect_equal("mass" "${c_mass}" "${j_mass}")
consumer_value(com_z c_com_z)
string(JSON j_com_z GET "${massprops}" com 2)
expect_equal("com z" "${c_com_z}" "${j_com_z}")
consumer_value(izz c_izz)
string(JSON j_izz GET "${massprops}" inertia 2 2)
expect_equal("Izz" "${c_izz}" "${j_izz}")
consumer_value(positive_spanning c_span)
string(JSON j_span GET "${analysis}" positive_spanning)
if(j_span STREQUAL "ON" OR j_span STREQUAL "true")
  set(j_span 1)
else()
  set(j_span 0)
endif()
expect_equal("positive spanning" "${c_span}" "${j_span}")
consumer_value(capability_radius c_radius)
string(JSON j_radius GET "${analysis}" capability_radius)
expect_equal("capability radius" "${c_radius}" "${j_radius}")
message(STATUS "install test: the consumer built against ${prefix} agrees with the installed CLI")
