vfleet_library(vfleet_shore_station SOURCES shore_station.cpp DEPS vfleet_transport vfleet_service_support)
vfleet_executable(vfleet-shore SOURCES main.cpp DEPS vfleet_shore_station vfleet_mission vfleet_scenario CLI11::CLI11)
