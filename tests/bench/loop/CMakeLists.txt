add_executable(vfleet-bench-loop control_loop_bench.cpp)
target_link_libraries(vfleet-bench-loop PRIVATE vfleet_transport vfleet_msgs vfleet_field)
set_target_properties(vfleet-bench-loop PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bench)
vfleet_warnings(vfleet-bench-loop)
