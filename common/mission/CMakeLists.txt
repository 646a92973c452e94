# Missions as plain values, their file format, their one set of checks, and the high-level
# controller that runs them: phases, transitions, conditions, bindings. Pure logic.
vfleet_library(vfleet_mission
  SOURCES geometry.cpp dead_end.cpp mission_yaml.cpp validate_mission.cpp mission_digest.cpp controller.cpp
  DEPS vfleet_field vfleet_config vfleet_core)
