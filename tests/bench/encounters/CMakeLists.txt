# The randomized encounter suite: reactive vs predictive avoidance on the in-process fleet.
add_executable(vfleet-bench-encounters encounter_bench.cpp encounter_suite.cpp)
target_link_libraries(vfleet-bench-encounters PRIVATE vfleet_in_process_fleet vfleet_mission)
set_target_properties(vfleet-bench-encounters PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bench)
vfleet_warnings(vfleet-bench-encounters)
