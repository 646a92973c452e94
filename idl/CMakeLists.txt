# The wire contract (vfleet.idl). Code is generated into the build folder at build time and never
# committed. Only common/transport/<backend>/ (and its tests and the raw DDS benchmark) link it.

set(VFLEET_IDL ${CMAKE_CURRENT_SOURCE_DIR}/vfleet.idl)

if(VFLEET_DDS STREQUAL "fastdds")
  find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)
  # Generated into <build>/idl/fastdds/vfleet_wire/, included as "vfleet_wire/vfleetPubSubTypes.h".
  set(gen_root ${CMAKE_CURRENT_BINARY_DIR}/fastdds)
  set(gen ${gen_root}/vfleet_wire)
  set(gen_files ${gen}/vfleet.cxx ${gen}/vfleet.h ${gen}/vfleetPubSubTypes.cxx ${gen}/vfleetPubSubTypes.h)
  # No -typeobject: Fast DDS type objects never match Cyclone writers (shared/dds-notes.md §2).
  add_custom_command(
    OUTPUT ${gen_files}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}
    COMMAND ${FASTDDSGEN_EXECUTABLE} -replace -d ${gen} ${VFLEET_IDL}
    DEPENDS ${VFLEET_IDL}
    COMMENT "fastddsgen: generating the Fast DDS wire types from vfleet.idl"
    VERBATIM)

  # Generated code is built without the project's warning flags, and its headers are SYSTEM so
  # that they do not trip them in the backend either.
  add_library(vfleet_wire_fastdds STATIC ${gen}/vfleet.cxx ${gen}/vfleetPubSubTypes.cxx)
  target_include_directories(vfleet_wire_fastdds SYSTEM PUBLIC ${gen_root})
  target_link_libraries(vfleet_wire_fastdds PUBLIC fastrtps fastcdr)
  set_target_properties(vfleet_wire_fastdds PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()
