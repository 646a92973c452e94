# Helpers shared by the tests.

# One distinctive value of every message, and field-by-field equality: the conversion tests of
# every bus and the transport peers (two processes agreeing on what was sent).
add_library(vfleet_test_samples STATIC sample_messages.cpp)
target_link_libraries(vfleet_test_samples PUBLIC vfleet_msgs)
vfleet_warnings(vfleet_test_samples)

# A child process with pipes to its stdin and from its stdout, and the test process's own DDS domain.
add_library(vfleet_test_peer_process STATIC peer_process.cpp)
target_link_libraries(vfleet_test_peer_process PUBLIC vfleet_transport_memory)
vfleet_warnings(vfleet_test_peer_process)

# The in-process fleet: the services' logic on the in-process bus.
vfleet_library(vfleet_in_process_fleet SOURCES in_process_fleet.cpp
  DEPS vfleet_boat_node vfleet_physics_node vfleet_shore_station vfleet_ais_broadcaster vfleet_transport_memory
       vfleet_scenario)
target_compile_definitions(vfleet_in_process_fleet PRIVATE
  VFLEET_SERVICE_SCENARIOS="${PROJECT_SOURCE_DIR}/tests/unit/services/scenarios")

# The in-process fleet as a program, writing the run folder's tables (tests/integration: in_process).
vfleet_executable(vfleet-test-in-process SOURCES in_process_run.cpp DEPS vfleet_in_process_fleet vfleet_launcher)
set_target_properties(vfleet-test-in-process PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${VFLEET_TEST_BIN_DIR})
