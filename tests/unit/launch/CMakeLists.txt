# The launcher's process handling (services/launch/).
vfleet_catch_test(launch_tests SOURCES process_group_test.cpp supervisor_test.cpp DEPS vfleet_launcher)
