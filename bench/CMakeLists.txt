# satlayout_add_bench(NAME SOURCE [LIBS ...])
function(satlayout_add_bench name source)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE satlayout satlayout_flags benchmark::benchmark ${ARG_LIBS})
endfunction()

satlayout_add_bench(bench_mass_properties bench_mass_properties.cpp)
satlayout_add_bench(bench_allocation bench_allocation.cpp)
target_compile_definitions(bench_allocation PRIVATE SATLAYOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
satlayout_add_bench(bench_capability bench_capability.cpp)
satlayout_add_bench(bench_thruster_design bench_thruster_design.cpp)
target_compile_definitions(bench_thruster_design PRIVATE SATLAYOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
satlayout_add_bench(bench_attitude bench_attitude.cpp)
target_compile_definitions(bench_attitude PRIVATE SATLAYOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# bench_layout draws its instances from the layout family's generator (tools/layout_family).
satlayout_add_bench(bench_layout bench_layout.cpp LIBS satlayout_layout_family)
