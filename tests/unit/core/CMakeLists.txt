vfleet_catch_test(core_tests SOURCES angles_test.cpp decimal_test.cpp DEPS vfleet_core)
