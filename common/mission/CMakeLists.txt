# The high-level controller: missions, phases, transitions, conditions. Pure logic.
vfleet_library(vfleet_mission
  SOURCES geometry.cpp mission_yaml.cpp validate_mission.cpp controller.cpp
  DEPS vfleet_msgs vfleet_field vfleet_config vfleet_core)
