satlayout_add_test(run_hooks_test run_hooks_test.cpp)
satlayout_add_test(massprops_test massprops_test.cpp)
satlayout_add_test(thrusters_analyze_test thrusters_analyze_test.cpp)
satlayout_add_test(thrusters_allocate_test thrusters_allocate_test.cpp)
satlayout_add_test(thrusters_optimize_test thrusters_optimize_test.cpp)
satlayout_add_test(thrusters_study_test thrusters_study_test.cpp)
satlayout_add_test(thrusters_compare_test thrusters_compare_test.cpp)
satlayout_add_test(thrusters_simulate_test thrusters_simulate_test.cpp)
satlayout_add_test(layout_optimize_test layout_optimize_test.cpp)
satlayout_add_test(layout_check_test layout_check_test.cpp)
satlayout_add_test(layout_design_test layout_design_test.cpp)
# docs/api.md's examples, compiled and run as written there (doc_examples.py).
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/doc_examples_test.cpp
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/doc_examples.py ${PROJECT_SOURCE_DIR}/docs/api.md
          ${CMAKE_CURRENT_BINARY_DIR}/doc_examples_test.cpp
  DEPENDS ${PROJECT_SOURCE_DIR}/docs/api.md ${CMAKE_CURRENT_SOURCE_DIR}/doc_examples.py
  COMMENT "docs/api.md examples -> doc_examples_test.cpp")
satlayout_add_test(doc_examples_test ${CMAKE_CURRENT_BINARY_DIR}/doc_examples_test.cpp)
target_include_directories(doc_examples_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
