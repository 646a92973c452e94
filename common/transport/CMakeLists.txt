# The typed bus (bus.hpp, topics.hpp: middleware-free) and its DDS backend, chosen by VFLEET_DDS.
# Only this library sees generated wire types or DDS headers: they are PRIVATE dependencies, so
# services linking vfleet_transport get neither on their include path.

if(VFLEET_DDS STREQUAL "fastdds")
  vfleet_library(vfleet_transport
    SOURCES
      fastdds/bus.cpp
      fastdds/participant.cpp
      fastdds/profile.cpp
      fastdds/transport_check.cpp
      fastdds/endpoint_qos.cpp
      fastdds/field_path.cpp
      fastdds/convert_vehicle.cpp
      fastdds/convert_environment.cpp
      fastdds/convert_contacts.cpp
      fastdds/convert_mission.cpp
      fastdds/convert_fleet.cpp
    DEPS vfleet_msgs vfleet_core)
  # tinyxml2 comes with fastrtps (it parses the same profiles); it reads profile names and gives
  # line-numbered syntax errors (fastdds/profile.cpp).
  target_link_libraries(vfleet_transport PRIVATE vfleet_wire_fastdds fastrtps fastcdr tinyxml2::tinyxml2)
  # The default profile: the loopback one of this source tree (BusOptions::profile_path and
  # $VFLEET_DDS_PROFILE override it).
  target_compile_definitions(vfleet_transport PRIVATE
    VFLEET_DEFAULT_DDS_PROFILE="${PROJECT_SOURCE_DIR}/deploy/dds/fastdds-loopback.xml")
else()
  message(FATAL_ERROR "VFLEET_DDS=${VFLEET_DDS}: the transport backend for it is not written yet "
                      "(common/transport/ has only fastdds/)")
endif()
