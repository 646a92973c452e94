# The plain messages' helpers (common/msgs/).
vfleet_catch_test(msgs_tests SOURCES contact_lists_by_step_test.cpp DEPS vfleet_msgs)
