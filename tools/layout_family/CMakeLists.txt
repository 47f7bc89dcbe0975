# The layout benchmark family (issue 13; README.md): a generator of layout
# problems built around a known feasible packing, a runner and the gap
# tables. A library (also used by bench/bench_layout) and one program.
add_library(satlayout_layout_family STATIC family/layout_family.cpp family/family_table.cpp)
target_include_directories(satlayout_layout_family PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(satlayout_layout_family PUBLIC satlayout satlayout_flags)
add_executable(layout_family layout_family_main.cpp)
target_link_libraries(layout_family PRIVATE satlayout_layout_family)
