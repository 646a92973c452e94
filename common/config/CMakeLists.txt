# Strict YAML reading for missions and scenarios.
vfleet_library(vfleet_config SOURCES yaml_reader.cpp DEPS vfleet_core yaml-cpp Eigen3::Eigen)
