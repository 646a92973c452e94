vfleet_library(vfleet_physics_node SOURCES physics_node.cpp
  DEPS vfleet_scenario vfleet_vehicle vfleet_transport vfleet_service_support)
vfleet_executable(vfleet-physics SOURCES main.cpp DEPS vfleet_physics_node vfleet_service_support CLI11::CLI11)
