# The typed bus (bus.hpp, topics.hpp: middleware-free) and its implementations: the in-process bus
# (memory/, always built: unit tests of the services run on it) and the DDS backend chosen by
# VFLEET_DDS. Only the backend sees generated wire types or DDS headers: they are PRIVATE
# dependencies, so services linking vfleet_transport get neither on their include path.

# The IDL's text, compiled in: recordings carry it as their schemas (raw_bus.hpp WireIdlText).
set(idl_file ${PROJECT_SOURCE_DIR}/idl/vfleet.idl)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${idl_file})
file(READ ${idl_file} idl_text)
if(idl_text MATCHES "\\)vfleet_idl\"")
  message(FATAL_ERROR "vfleet.idl contains the raw string delimiter used to embed it")
endif()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/wire_idl_text.cpp CONTENT
  "// Generated from idl/vfleet.idl by common/transport/CMakeLists.txt.\n#include \"common/transport/raw_bus.hpp\"\nconst char* vfleet::transport::WireIdlText() {\n  return R\"vfleet_idl(@idl_text@)vfleet_idl\";\n}\n" @ONLY)

# What needs no middleware: the in-process bus, the wire's bounds and paths, the domain claim.
vfleet_library(vfleet_transport_memory
  SOURCES
    memory/memory_bus.cpp
    wire_support/bounds.cpp
    wire_support/field_path.cpp
    wire_support/type_names.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/wire_idl_text.cpp
    domain_claim.cpp
    discovery_server.cpp
  DEPS vfleet_msgs vfleet_core)

# Whether and how a DDS participant is secured (both backends; OpenSSL, no middleware).
vfleet_library(vfleet_transport_security SOURCES security_policy.cpp DEPS vfleet_transport_memory vfleet_security)

if(VFLEET_DDS STREQUAL "fastdds")
  vfleet_library(vfleet_transport
    SOURCES
      fastdds/bus.cpp
      fastdds/raw_bus.cpp
      fastdds/participant.cpp
      fastdds/profile.cpp
      fastdds/transport_check.cpp
      fastdds/discovery_client.cpp
      fastdds/endpoint_qos.cpp
      fastdds/convert_vehicle.cpp
      fastdds/convert_environment.cpp
      fastdds/convert_contacts.cpp
      fastdds/convert_mission.cpp
      fastdds/convert_fleet.cpp
    DEPS vfleet_transport_memory vfleet_transport_security vfleet_msgs vfleet_core)
  # tinyxml2 comes with fastrtps (it parses the same profiles); it reads profile names and gives
  # line-numbered syntax errors (fastdds/profile.cpp).
  target_link_libraries(vfleet_transport PRIVATE vfleet_wire_fastdds fastrtps fastcdr tinyxml2::tinyxml2)
  # The default profile: the loopback one of this source tree (BusOptions::profile_path and
  # $VFLEET_DDS_PROFILE override it).
  target_compile_definitions(vfleet_transport PRIVATE
    VFLEET_DEFAULT_DDS_PROFILE="${PROJECT_SOURCE_DIR}/deploy/dds/fastdds-loopback.xml")
elseif(VFLEET_DDS STREQUAL "cyclonedds")
  # The conversions alone, so that their tests need no participant.
  vfleet_library(vfleet_wire_convert_cyclonedds
    SOURCES
      cyclonedds/convert_vehicle.cpp
      cyclonedds/convert_environment.cpp
      cyclonedds/convert_contacts.cpp
      cyclonedds/convert_mission.cpp
      cyclonedds/convert_fleet.cpp
    DEPS vfleet_transport_memory vfleet_msgs vfleet_core vfleet_wire_cyclonedds)
  vfleet_library(vfleet_transport
    SOURCES
      cyclonedds/bus.cpp
      cyclonedds/raw_bus.cpp
      cyclonedds/participant.cpp
      cyclonedds/config.cpp
      cyclonedds/endpoint_qos.cpp
    DEPS vfleet_transport_memory vfleet_transport_security vfleet_msgs vfleet_core)
  target_link_libraries(vfleet_transport PRIVATE vfleet_wire_convert_cyclonedds vfleet_wire_cyclonedds
                                                 CycloneDDS::ddsc tinyxml2::tinyxml2)
  # The default configuration: the loopback one of this source tree (BusOptions::profile_path and
  # $VFLEET_CYCLONEDDS_CONFIG override it).
  target_compile_definitions(vfleet_transport PRIVATE
    VFLEET_DEFAULT_DDS_PROFILE="${PROJECT_SOURCE_DIR}/deploy/dds/cyclonedds-loopback.xml")
elseif(VFLEET_DDS STREQUAL "none")
  vfleet_library(vfleet_transport SOURCES memory/no_dds.cpp DEPS vfleet_transport_memory vfleet_msgs vfleet_core)
else()
  message(FATAL_ERROR "VFLEET_DDS=${VFLEET_DDS}: no transport backend of that name")
endif()
