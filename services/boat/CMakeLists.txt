vfleet_library(vfleet_boat_node SOURCES contact_picture.cpp failsafe_monitor.cpp boat_node.cpp boat_replay.cpp
  DEPS vfleet_mission vfleet_vehicle vfleet_transport vfleet_service_support vfleet_field vfleet_record)
vfleet_executable(vfleet-boat SOURCES main.cpp DEPS vfleet_boat_node vfleet_service_support CLI11::CLI11)
