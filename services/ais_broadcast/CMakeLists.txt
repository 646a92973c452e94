# The contact broadcaster behind `vfleet-ais broadcast`.
vfleet_library(vfleet_ais_broadcaster SOURCES broadcaster.cpp broadcast_command.cpp contact_priority.cpp contact_range.cpp
  DEPS vfleet_ais vfleet_ais_cli vfleet_scenario vfleet_transport vfleet_service_support CLI11::CLI11)
