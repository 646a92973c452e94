# Benchmarks: not part of the test run. Run them with deploy/run-benchmarks.sh.
find_package(benchmark REQUIRED)
add_executable(vfleet-bench-field field_bench.cpp)
target_link_libraries(vfleet-bench-field PRIVATE vfleet_field benchmark::benchmark)
set_target_properties(vfleet-bench-field PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bench)
vfleet_warnings(vfleet-bench-field)
