vfleet_library(vfleet_launcher SOURCES process_group.cpp supervisor.cpp checks.cpp report.cpp recorder.cpp launcher.cpp
                                      scenario_summary.cpp
  DEPS vfleet_scenario vfleet_mission vfleet_plot vfleet_transport vfleet_security vfleet_service_support nlohmann_json::nlohmann_json)
vfleet_executable(vfleet-launch SOURCES main.cpp DEPS vfleet_launcher CLI11::CLI11)
