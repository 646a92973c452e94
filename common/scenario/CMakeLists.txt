# Scenario files: the world, boats, obstacles, clock and checks of a run.
vfleet_library(vfleet_scenario SOURCES scenario.cpp DEPS vfleet_mission vfleet_config vfleet_msgs vfleet_core)
