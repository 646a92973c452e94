# libFuzzer targets: built only with -DVFLEET_BUILD_FUZZERS=ON and clang. deploy/fuzz-ais.sh
# configures a separate build folder for them and runs them for a bounded time.
if(NOT VFLEET_BUILD_FUZZERS)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "VFLEET_BUILD_FUZZERS needs clang (configure with CXX=clang++): fuzz targets not built")
  return()
endif()

set(VFLEET_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

# Instrumented copies of the code under test: coverage feedback and the sanitizers need it
# compiled with -fsanitize=fuzzer-no-link, and the normal targets must stay as they are.
function(vfleet_fuzz_copy name original)
  get_target_property(sources ${original} SOURCES)
  get_target_property(dir ${original} SOURCE_DIR)
  list(TRANSFORM sources PREPEND "${dir}/")
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer-no-link ${VFLEET_FUZZ_FLAGS})
  vfleet_warnings(${name})
endfunction()

vfleet_fuzz_copy(vfleet_ais_fuzz vfleet_ais)
target_link_libraries(vfleet_ais_fuzz PUBLIC vfleet_core Eigen3::Eigen)
vfleet_fuzz_copy(vfleet_ais_cli_fuzz vfleet_ais_cli)
target_link_libraries(vfleet_ais_cli_fuzz PUBLIC vfleet_ais_fuzz nlohmann_json::nlohmann_json)

add_executable(fuzz_ais_decoder fuzz_ais_decoder.cpp)
target_compile_options(fuzz_ais_decoder PRIVATE -fsanitize=fuzzer ${VFLEET_FUZZ_FLAGS})
target_link_options(fuzz_ais_decoder PRIVATE -fsanitize=fuzzer ${VFLEET_FUZZ_FLAGS})
target_link_libraries(fuzz_ais_decoder PRIVATE vfleet_ais_cli_fuzz)
set_target_properties(fuzz_ais_decoder PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/fuzz)
vfleet_warnings(fuzz_ais_decoder)
