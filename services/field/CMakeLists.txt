vfleet_library(vfleet_field_cli SOURCES commands.cpp DEPS vfleet_field vfleet_plot)
vfleet_executable(vfleet-field SOURCES main.cpp DEPS vfleet_field_cli CLI11::CLI11)
