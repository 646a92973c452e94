# libFuzzer targets: built only with -DVFLEET_BUILD_FUZZERS=ON and clang. deploy/fuzz.sh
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

# A libFuzzer program in build-fuzz/tests/fuzz/, linking the instrumented copies it tests.
function(vfleet_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${VFLEET_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${VFLEET_FUZZ_FLAGS})
  target_link_libraries(${name} PRIVATE ${ARGN})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/fuzz)
  vfleet_warnings(${name})
endfunction()

vfleet_fuzz_copy(vfleet_ais_fuzz vfleet_ais)
target_link_libraries(vfleet_ais_fuzz PUBLIC vfleet_core Eigen3::Eigen)
vfleet_fuzz_copy(vfleet_ais_cli_fuzz vfleet_ais_cli)
target_link_libraries(vfleet_ais_cli_fuzz PUBLIC vfleet_ais_fuzz nlohmann_json::nlohmann_json)
vfleet_fuzz_target(fuzz_ais_decoder vfleet_ais_cli_fuzz)


# The MCAP reader: every recording vfleet reads goes through it.
find_package(ZLIB REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
vfleet_fuzz_copy(vfleet_record_fuzz vfleet_record)
target_link_libraries(vfleet_record_fuzz PUBLIC vfleet_core ZLIB::ZLIB PkgConfig::ZSTD)

# The YAML inputs: scenario, mission file, field tree (and what they are built of, instrumented
# too: only the vehicle models and the core are linked as they are).
vfleet_fuzz_copy(vfleet_config_fuzz vfleet_config)
target_link_libraries(vfleet_config_fuzz PUBLIC vfleet_core yaml-cpp Eigen3::Eigen)
vfleet_fuzz_copy(vfleet_field_fuzz vfleet_field)
target_link_libraries(vfleet_field_fuzz PUBLIC vfleet_config_fuzz vfleet_core Eigen3::Eigen yaml-cpp)
vfleet_fuzz_copy(vfleet_mission_fuzz vfleet_mission)
target_link_libraries(vfleet_mission_fuzz PUBLIC vfleet_field_fuzz vfleet_config_fuzz vfleet_core)
vfleet_fuzz_copy(vfleet_msgs_fuzz vfleet_msgs)
target_link_libraries(vfleet_msgs_fuzz PUBLIC vfleet_mission_fuzz vfleet_field_fuzz vfleet_vehicle vfleet_core)
vfleet_fuzz_copy(vfleet_scenario_fuzz vfleet_scenario)
target_link_libraries(vfleet_scenario_fuzz PUBLIC vfleet_mission_fuzz vfleet_config_fuzz vfleet_msgs_fuzz vfleet_core)

vfleet_fuzz_target(fuzz_mcap_reader vfleet_record_fuzz)
vfleet_fuzz_target(fuzz_yaml_inputs vfleet_scenario_fuzz)
vfleet_fuzz_target(fuzz_mission_spec vfleet_mission_fuzz)
