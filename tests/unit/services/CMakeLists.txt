# The services' logic in one process (boat, physics, shore, broadcaster), on the in-process bus
# and a manual clock (tests/support/in_process_fleet.hpp): no DDS, no second process.
vfleet_catch_test(service_tests
  SOURCES boat_node_test.cpp contact_picture_test.cpp physics_node_test.cpp shore_station_test.cpp broadcaster_test.cpp failsafe_test.cpp fleet_picture_test.cpp
    recorder_test.cpp
  DEPS vfleet_in_process_fleet vfleet_test_samples vfleet_view vfleet_launcher)
