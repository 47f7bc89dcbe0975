satlayout_add_test(units_test units_test.cpp)
satlayout_add_test(error_test error_test.cpp)
