# satlayout_add_test(NAME SOURCE [LIBS ...]): one GoogleTest program per test
# file, each of its tests registered with ctest under its own name.
function(satlayout_add_test name source)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE satlayout satlayout_flags GTest::gtest_main ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    SATLAYOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SATLAYOUT_CLI="$<TARGET_FILE:satlayout_cli>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "SATLAYOUT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()
