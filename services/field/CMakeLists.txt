vfleet_library(vfleet_field_cli SOURCES commands.cpp sim_command.cpp track_plot.cpp
               DEPS vfleet_field vfleet_plot vfleet_vehicle)
vfleet_executable(vfleet-field SOURCES main.cpp DEPS vfleet_field_cli CLI11::CLI11)
