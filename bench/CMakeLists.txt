# satlayout_add_bench(NAME SOURCE [LIBS ...])
function(satlayout_add_bench name source)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE satlayout satlayout_flags benchmark::benchmark ${ARG_LIBS})
endfunction()

satlayout_add_bench(bench_mass_properties bench_mass_properties.cpp)
satlayout_add_bench(bench_layout bench_layout.cpp)
