# The raw round-trip baseline of each vendor (not part of the test run): include from
# tests/bench/CMakeLists.txt with add_subdirectory(dds). One measurement (ddsping_main.cpp), the
# vendor's endpoints from the build's backend. The backend is linked for its profile loading,
# loopback check and topic QoS only: the data path is the vendor's API on the generated types.
if(VFLEET_DDS STREQUAL "fastdds")
  add_executable(vfleet-bench-ddsping ddsping_main.cpp fastdds_ping.cpp)
  target_link_libraries(vfleet-bench-ddsping PRIVATE vfleet_transport vfleet_wire_fastdds fastrtps fastcdr)
elseif(VFLEET_DDS STREQUAL "cyclonedds")
  add_executable(vfleet-bench-ddsping ddsping_main.cpp cyclonedds_ping.cpp)
  target_link_libraries(vfleet-bench-ddsping PRIVATE vfleet_transport vfleet_wire_cyclonedds)
else()
  return()
endif()
target_include_directories(vfleet-bench-ddsping PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(vfleet-bench-ddsping PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bench)
vfleet_warnings(vfleet-bench-ddsping)
