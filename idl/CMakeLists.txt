# The wire contract (vfleet.idl). Code is generated into the build folder at build time and never
# committed. Only common/transport/<backend>/ (and its tests and the raw DDS benchmark) link it.

set(VFLEET_IDL ${CMAKE_CURRENT_SOURCE_DIR}/vfleet.idl)

if(VFLEET_DDS STREQUAL "fastdds")
  find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)
  # Generated into <build>/idl/fastdds/vfleet_wire/, included as "vfleet_wire/vfleetPubSubTypes.h".
  set(gen_root ${CMAKE_CURRENT_BINARY_DIR}/fastdds)
  set(gen ${gen_root}/vfleet_wire)
  set(gen_files ${gen}/vfleet.cxx ${gen}/vfleet.h ${gen}/vfleetPubSubTypes.cxx ${gen}/vfleetPubSubTypes.h)
  # No -typeobject: Fast DDS type objects never match Cyclone writers (docs/dds.md §2).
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

if(VFLEET_DDS STREQUAL "cyclonedds")
  # Generated into <build>/idl/cyclonedds/vfleet_wire_c/, included as "vfleet_wire_c/vfleet.h".
  # -t: no type information (it delays Cyclone -> Fast DDS matching by 1 s, and Fast DDS 2.9 does
  # not use it); -x final: the extensibility both vendors agree on (docs/dds.md §2).
  find_program(IDLC_EXECUTABLE idlc REQUIRED)  # Debian: cyclonedds-tools
  set(gen_root ${CMAKE_CURRENT_BINARY_DIR}/cyclonedds)
  set(gen ${gen_root}/vfleet_wire_c)
  add_custom_command(
    OUTPUT ${gen}/vfleet.c ${gen}/vfleet.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}
    COMMAND ${IDLC_EXECUTABLE} -t -x final -Wno-implicit-extensibility -o ${gen} ${VFLEET_IDL}
    DEPENDS ${VFLEET_IDL}
    COMMENT "idlc: generating the Cyclone DDS wire types from vfleet.idl"
    VERBATIM)
  add_library(vfleet_wire_cyclonedds STATIC ${gen}/vfleet.c)
  target_include_directories(vfleet_wire_cyclonedds SYSTEM PUBLIC ${gen_root})
  target_link_libraries(vfleet_wire_cyclonedds PUBLIC CycloneDDS::ddsc)
  set_target_properties(vfleet_wire_cyclonedds PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()
