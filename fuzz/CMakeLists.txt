# The fuzzing entry points are built in every build (the corpus replay test
# in tests/fuzz uses them); the libFuzzer programs only with
# -DSATLAYOUT_FUZZ=ON and clang (scripts/fuzz.sh).
add_library(satlayout_fuzz_entry STATIC fuzz_entry.cpp)
target_include_directories(satlayout_fuzz_entry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(satlayout_fuzz_entry PUBLIC satlayout PRIVATE satlayout_flags)

if(SATLAYOUT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SATLAYOUT_FUZZ needs clang (CXX=clang++)")
  endif()
  foreach(target parts thrusters layout result)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE satlayout_fuzz_entry satlayout_flags)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
