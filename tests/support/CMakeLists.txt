# Helpers shared by the tests. The in-process fleet: the services' logic on the in-process bus.
vfleet_library(vfleet_in_process_fleet SOURCES in_process_fleet.cpp
  DEPS vfleet_boat_node vfleet_physics_node vfleet_shore_station vfleet_ais_broadcaster vfleet_transport_memory
       vfleet_scenario)
target_compile_definitions(vfleet_in_process_fleet PRIVATE
  VFLEET_SERVICE_SCENARIOS="${PROJECT_SOURCE_DIR}/tests/unit/services/scenarios")
