# Tests of the transport: conversions and profile checks (unit), and the bus over real loopback DDS
# between processes (integration: they use a domain id of their own, see tests/support/peer_process.hpp). The
# same bus tests run on either backend; with VFLEET_INTEROP_BUILD (a build folder of the other
# backend, see tests/CMakeLists.txt) the interop tests exchange every topic across vendors.

# What needs no middleware (the in-process bus, domain claims): tested once, with the core.
if(VFLEET_BUILD_CORE_TESTS)
  vfleet_catch_test(transport_core_tests SOURCES memory_bus_test.cpp domain_claim_test.cpp discovery_server_test.cpp
                    wire_contract_test.cpp
                    DEPS vfleet_transport_memory vfleet_test_samples)
endif()

if(VFLEET_DDS STREQUAL "none")
  return()
endif()

add_library(vfleet_transport_test_support STATIC topic_exchange.cpp)
target_link_libraries(vfleet_transport_test_support PUBLIC vfleet_transport vfleet_test_samples vfleet_test_peer_process)
vfleet_warnings(vfleet_transport_test_support)

add_executable(transport_peer transport_peer.cpp)
target_link_libraries(transport_peer PRIVATE vfleet_transport_test_support)
set_target_properties(transport_peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${VFLEET_TEST_BIN_DIR})
vfleet_warnings(transport_peer)

if(VFLEET_DDS STREQUAL "fastdds")
  # The backend's own headers (conversions, profile loading) see the generated types and Fast DDS.
  set(backend_deps vfleet_transport_test_support vfleet_wire_fastdds fastrtps fastcdr)
  vfleet_catch_test(transport_tests
    SOURCES fastdds_convert_test.cpp fastdds_profile_test.cpp
    DEPS ${backend_deps})
  set(backend_bus_tests bus_fastdds_test.cpp)
  # A raw Fast DDS writer of impossible values, for this build's bus tests and the Cyclone
  # build's interop tests.
  add_executable(bad_sample_peer bad_sample_peer.cpp)
  target_link_libraries(bad_sample_peer PRIVATE vfleet_test_samples ${backend_deps})
  set_target_properties(bad_sample_peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${VFLEET_TEST_BIN_DIR})
  vfleet_warnings(bad_sample_peer)
else()
  vfleet_catch_test(transport_convert_tests
    SOURCES cyclonedds_convert_test.cpp
    DEPS vfleet_wire_convert_cyclonedds vfleet_test_samples)
  set(backend_deps vfleet_transport_test_support vfleet_wire_convert_cyclonedds vfleet_wire_cyclonedds
                   CycloneDDS::ddsc tinyxml2::tinyxml2)
  vfleet_catch_test(transport_tests
    SOURCES cyclonedds_config_test.cpp
    DEPS ${backend_deps})
  set(backend_bus_tests bus_cyclonedds_test.cpp)
endif()
target_compile_definitions(transport_tests PRIVATE
  VFLEET_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VFLEET_TRANSPORT_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

vfleet_catch_test(transport_dds_tests
  SOURCES bus_test.cpp raw_decode_test.cpp ${backend_bus_tests}
  DEPS ${backend_deps}
  LABELS integration)
add_dependencies(transport_dds_tests transport_peer)
target_compile_definitions(transport_dds_tests PRIVATE VFLEET_TRANSPORT_PEER="$<TARGET_FILE:transport_peer>")
if(TARGET bad_sample_peer)
  add_dependencies(transport_dds_tests bad_sample_peer)
  target_compile_definitions(transport_dds_tests PRIVATE VFLEET_BAD_SAMPLE_PEER="$<TARGET_FILE:bad_sample_peer>")
endif()

if(VFLEET_INTEROP_BUILD)
  vfleet_catch_test(transport_interop_tests
    SOURCES interop_test.cpp
    DEPS vfleet_transport_test_support
    LABELS "integration;interop")
  target_compile_definitions(transport_interop_tests PRIVATE
    VFLEET_TRANSPORT_PEER="$<TARGET_FILE:transport_peer>" VFLEET_INTEROP_PEER="${VFLEET_INTEROP_BUILD}/tests/transport_peer")
  # The other build's raw Fast DDS writer of impossible values, when the other build is Fast DDS.
  if(EXISTS "${VFLEET_INTEROP_BUILD}/tests/bad_sample_peer")
    target_compile_definitions(transport_interop_tests PRIVATE
      VFLEET_INTEROP_BAD_SAMPLE_PEER="${VFLEET_INTEROP_BUILD}/tests/bad_sample_peer")
  endif()
endif()
