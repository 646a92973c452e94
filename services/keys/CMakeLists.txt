vfleet_library(vfleet_keys SOURCES documents.cpp keystore_maker.cpp DEPS vfleet_security)
vfleet_executable(vfleet-keys SOURCES main.cpp DEPS vfleet_keys vfleet_scenario CLI11::CLI11)
