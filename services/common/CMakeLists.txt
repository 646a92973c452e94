vfleet_library(vfleet_service_support SOURCES service_support.cpp DEPS vfleet_transport CLI11::CLI11)
