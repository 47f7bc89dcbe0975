# The layout family tool (tools/layout_family): its generator and its tables.
satlayout_add_test(layout_family_test layout_family_test.cpp LIBS satlayout_layout_family)
satlayout_add_test(family_table_test family_table_test.cpp LIBS satlayout_layout_family)
