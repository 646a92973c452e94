# The raw Fast DDS round-trip baseline (not part of the test run): include from
# tests/bench/CMakeLists.txt with add_subdirectory(dds). Paths are relative to this folder so
# that the program also builds when this folder is added from another tree.
if(NOT VFLEET_DDS STREQUAL "fastdds")
  return()
endif()

add_executable(vfleet-bench-ddsping ddsping.cpp)
# The backend is linked for its profile loading, loopback check and topic QoS only: the data path
# is plain Fast DDS on the generated types.
target_link_libraries(vfleet-bench-ddsping PRIVATE vfleet_transport vfleet_wire_fastdds fastrtps fastcdr)
set_target_properties(vfleet-bench-ddsping PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bench)
vfleet_warnings(vfleet-bench-ddsping)
