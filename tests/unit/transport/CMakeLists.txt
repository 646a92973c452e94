# Tests of the transport (the Fast DDS backend): conversions and profile checks (unit), and the
# bus over real loopback DDS between processes (integration: they use a domain id of their own,
# see peer_process.hpp).
if(NOT VFLEET_DDS STREQUAL "fastdds")
  return()
endif()

# Shared by the test program and the peer process it starts.
add_library(vfleet_transport_test_support STATIC sample_messages.cpp topic_exchange.cpp peer_process.cpp)
target_link_libraries(vfleet_transport_test_support PUBLIC vfleet_transport vfleet_msgs)
vfleet_warnings(vfleet_transport_test_support)

add_executable(transport_peer transport_peer.cpp)
target_link_libraries(transport_peer PRIVATE vfleet_transport_test_support)
set_target_properties(transport_peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${VFLEET_TEST_BIN_DIR})
vfleet_warnings(transport_peer)

# The backend's own headers (conversions, profile loading) see the generated types and Fast DDS.
set(backend_deps vfleet_transport_test_support vfleet_wire_fastdds fastrtps fastcdr)

vfleet_catch_test(transport_tests
  SOURCES convert_test.cpp profile_test.cpp
  DEPS ${backend_deps})
target_compile_definitions(transport_tests PRIVATE
  VFLEET_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VFLEET_TRANSPORT_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

vfleet_catch_test(transport_dds_tests
  SOURCES bus_test.cpp
  DEPS ${backend_deps}
  LABELS integration)
add_dependencies(transport_dds_tests transport_peer)
target_compile_definitions(transport_dds_tests PRIVATE VFLEET_TRANSPORT_PEER="$<TARGET_FILE:transport_peer>")
