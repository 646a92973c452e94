# vfleet-ais: the logic lives in vfleet_ais_cli (tested), main.cpp only parses arguments.
vfleet_library(vfleet_ais_cli
  SOURCES gpsd_json.cpp input.cpp summary.cpp decode_command.cpp contacts_command.cpp simulate_command.cpp
  DEPS vfleet_ais vfleet_scenario vfleet_service_support nlohmann_json::nlohmann_json)
vfleet_executable(vfleet-ais SOURCES main.cpp DEPS vfleet_ais_cli vfleet_ais_broadcaster CLI11::CLI11)
