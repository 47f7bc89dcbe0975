# The benchmark family's generator lives in bench/ (built with the benchmarks).
if(SATLAYOUT_BUILD_BENCH)
  satlayout_add_test(layout_family_test layout_family_test.cpp LIBS satlayout_layout_family)
  satlayout_add_test(family_table_test family_table_test.cpp LIBS satlayout_layout_family)
endif()
