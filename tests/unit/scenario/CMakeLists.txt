vfleet_catch_test(scenario_tests SOURCES scenario_test.cpp DEPS vfleet_scenario)
target_compile_definitions(scenario_tests PRIVATE VFLEET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
