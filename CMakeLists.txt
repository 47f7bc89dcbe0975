cmake_minimum_required(VERSION 3.25)
project(satlayout VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SATLAYOUT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SATLAYOUT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SATLAYOUT_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(SATLAYOUT_FUZZ "Build the libFuzzer programs in fuzz/ (clang only; instruments the whole build)" OFF)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Every target of the project gets the same warnings and sanitizer flags.
# Exported (its link options reach the users of a sanitized build).
add_library(satlayout_flags INTERFACE)
set_target_properties(satlayout_flags PROPERTIES EXPORT_NAME flags)
install(TARGETS satlayout_flags EXPORT satlayoutTargets)
target_compile_options(satlayout_flags INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12 reports -Wrestrict inside libstdc++'s std::string at -O2 (GCC bug
# 105651), a false positive in code that only concatenates strings.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(satlayout_flags INTERFACE -Wno-restrict)
endif()
if(SATLAYOUT_FUZZ)
  # Coverage instrumentation plus ASan and UBSan for every target; the
  # fuzz programs add -fsanitize=fuzzer (the libFuzzer main) at link time.
  target_compile_options(satlayout_flags INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g)
  target_link_options(satlayout_flags INTERFACE -fsanitize=address,undefined)
endif()
if(SATLAYOUT_SANITIZE)
  target_compile_options(satlayout_flags INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(satlayout_flags INTERFACE -fsanitize=address,undefined)
  # Eigen stops trusting glibc's 16-byte malloc alignment under
  # __SANITIZE_ADDRESS__ and then frees with its own offset scheme; Debian's
  # uninstrumented libpagmo allocates Eigen storage with plain malloc, which
  # our sanitized code would free (pagmo::cmaes). One scheme on both sides.
  target_compile_definitions(satlayout_flags INTERFACE EIGEN_MALLOC_ALREADY_ALIGNED=1)
  # GCC 12 with -fsanitize=address reports copies of a std::variant as reading
  # the inactive alternative's members uninitialised (false positive).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(satlayout_flags INTERFACE -Wno-maybe-uninitialized)
  endif()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(NLopt REQUIRED)
find_package(Pagmo REQUIRED)
find_package(TBB REQUIRED)  # parallel multi-start (optimize/layout_runs)
# LBFGSpp (Debian's liblbfgspp-dev, header-only, no CMake package): the
# unbounded L-BFGS of optimize/lbfgs.
find_path(LBFGSPP_INCLUDE_DIR LBFGSpp/Param.h REQUIRED)
add_library(satlayout_lbfgspp INTERFACE IMPORTED)
target_include_directories(satlayout_lbfgspp INTERFACE ${LBFGSPP_INCLUDE_DIR})
target_link_libraries(satlayout_lbfgspp INTERFACE Eigen3::Eigen)
# Header-only and private: users of the installed library need nothing of it.
set(SATLAYOUT_LBFGSPP_TARGET $<BUILD_INTERFACE:satlayout_lbfgspp>)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET cbc)
if(TARGET NLopt::nlopt)
  set(SATLAYOUT_NLOPT_TARGET NLopt::nlopt)
else()
  set(SATLAYOUT_NLOPT_TARGET NLopt::nlopt_cxx)
endif()

add_subdirectory(src/satlayout)
add_subdirectory(apps/satlayout)

# The installable package (docs/install.md): cmake --install BUILD --prefix P
# gives P/include/satlayout, P/lib/libsatlayout_*.a, P/bin/satlayout and
# P/lib/cmake/satlayout; find_package(satlayout CONFIG REQUIRED) +
# target_link_libraries(app satlayout::satlayout).
install(EXPORT satlayoutTargets NAMESPACE satlayout:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/satlayout)
configure_package_config_file(cmake/satlayoutConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/satlayoutConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/satlayout)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/satlayoutConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/satlayoutConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/satlayoutConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/satlayout)
add_subdirectory(fuzz)
add_subdirectory(tools/layout_family)

if(SATLAYOUT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  include(cmake/SatlayoutTest.cmake)
  add_subdirectory(tests)
endif()

if(SATLAYOUT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
