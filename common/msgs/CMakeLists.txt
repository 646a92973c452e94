# The wire contract as plain C++ values, with the names of their enumerators. No middleware here.
vfleet_library(vfleet_msgs SOURCES names.cpp DEPS vfleet_mission vfleet_field vfleet_vehicle vfleet_core)
