# Unit tests of common/ais and services/ais (label "unit"), the tests on the repository's real AIS
# sample (tests/data/ais/, label "data"), and the agreement with gpsd's decoder, a program of its
# own that reports itself skipped (exit 77) where gpsdecode (gpsd-clients) is not installed. The
# command line of vfleet-ais is tested in tests/cli/.
vfleet_catch_test(ais_tests
  SOURCES checksum_test.cpp sixbit_test.cpp nmea_sentence_test.cpp tag_block_test.cpp
          reassembler_test.cpp messages_test.cpp decoder_test.cpp contacts_test.cpp
          gpsd_json_test.cpp decode_command_test.cpp encoder_test.cpp traffic_test.cpp
  DEPS vfleet_ais vfleet_ais_cli)

set(VFLEET_AIS_SAMPLE_DIR "${PROJECT_SOURCE_DIR}/tests/data/ais")

vfleet_catch_test(ais_sample_data_tests SOURCES sample_data_test.cpp DEPS vfleet_ais LABELS data)
target_compile_definitions(ais_sample_data_tests PRIVATE VFLEET_AIS_SAMPLE_DIR="${VFLEET_AIS_SAMPLE_DIR}")

add_executable(ais_gpsdecode_compare gpsdecode_compare.cpp)
target_link_libraries(ais_gpsdecode_compare PRIVATE vfleet_ais nlohmann_json::nlohmann_json)
set_target_properties(ais_gpsdecode_compare PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${VFLEET_TEST_BIN_DIR})
vfleet_warnings(ais_gpsdecode_compare)
add_dependencies(ais_gpsdecode_compare vfleet-ais)
add_test(NAME ais_gpsdecode_agreement
         COMMAND ais_gpsdecode_compare $<TARGET_FILE:vfleet-ais> ${VFLEET_AIS_SAMPLE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(ais_gpsdecode_agreement PROPERTIES SKIP_RETURN_CODE 77 LABELS data)
