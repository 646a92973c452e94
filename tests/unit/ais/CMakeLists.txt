# Unit tests of common/ais and services/ais (label "unit"), and the tests on the shared AIS sample
# (label "data"): those are programs of their own that exit 77, reported by ctest as skipped,
# when ../shared/data/ais or gpsdecode is not present.
vfleet_catch_test(ais_tests
  SOURCES checksum_test.cpp sixbit_test.cpp nmea_sentence_test.cpp tag_block_test.cpp
          reassembler_test.cpp messages_test.cpp decoder_test.cpp contacts_test.cpp
          gpsd_json_test.cpp decode_command_test.cpp
  DEPS vfleet_ais vfleet_ais_cli)

set(VFLEET_AIS_SAMPLE_DIR "${PROJECT_SOURCE_DIR}/../shared/data/ais")

add_executable(ais_sample_data_test sample_data_test.cpp)
target_link_libraries(ais_sample_data_test PRIVATE vfleet_ais Catch2::Catch2)
target_compile_definitions(ais_sample_data_test PRIVATE VFLEET_AIS_SAMPLE_DIR="${VFLEET_AIS_SAMPLE_DIR}")
set_target_properties(ais_sample_data_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${VFLEET_TEST_BIN_DIR})
vfleet_warnings(ais_sample_data_test)
add_test(NAME ais_sample_data COMMAND ais_sample_data_test)
set_tests_properties(ais_sample_data PROPERTIES SKIP_RETURN_CODE 77 LABELS data)

add_executable(ais_gpsdecode_compare gpsdecode_compare.cpp)
target_link_libraries(ais_gpsdecode_compare PRIVATE vfleet_ais nlohmann_json::nlohmann_json)
set_target_properties(ais_gpsdecode_compare PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${VFLEET_TEST_BIN_DIR})
vfleet_warnings(ais_gpsdecode_compare)
add_dependencies(ais_gpsdecode_compare vfleet-ais)
add_test(NAME ais_gpsdecode_agreement
         COMMAND ais_gpsdecode_compare $<TARGET_FILE:vfleet-ais> ${VFLEET_AIS_SAMPLE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(ais_gpsdecode_agreement PROPERTIES SKIP_RETURN_CODE 77 LABELS data)

# The skip mechanism itself: without the data or without gpsdecode the programs say so and exit 77.
add_test(NAME ais_data_tests_skip_without_data
         COMMAND sh -c "VFLEET_AIS_SAMPLE_DIR=/nonexistent \"$0\" | grep -q '^SKIPPED: ' && { VFLEET_AIS_SAMPLE_DIR=/nonexistent \"$0\"; test $? -eq 77; } && { \"$1\" \"$2\" /nonexistent; test $? -eq 77; } && { PATH=/nonexistent \"$1\" \"$2\" ${VFLEET_AIS_SAMPLE_DIR}; test $? -eq 77; }"
                 $<TARGET_FILE:ais_sample_data_test> $<TARGET_FILE:ais_gpsdecode_compare> $<TARGET_FILE:vfleet-ais>)
set_tests_properties(ais_data_tests_skip_without_data PROPERTIES LABELS unit)

# The command-line contract: --help answers 0; bad usage and unreadable input are exit 2.
add_test(NAME ais_cli_help COMMAND vfleet-ais --help)
add_test(NAME ais_cli_decode_help COMMAND vfleet-ais decode --help)
add_test(NAME ais_cli_contacts_help COMMAND vfleet-ais contacts --help)
foreach(case IN ITEMS "no_subcommand|" "unknown_subcommand|frobnicate" "bad_option|decode --bogus"
                      "missing_file|decode /nonexistent/vfleet.nmea" "contacts_no_origin|contacts -"
                      "contacts_bad_origin|contacts --origin 95,0 /dev/null"
                      "contacts_bad_origin_text|contacts --origin 52.0;4.5 /dev/null")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 args)
  add_test(NAME ais_cli_${name}
           COMMAND sh -c "\"$0\" ${args} </dev/null >/dev/null 2>&1; test $? -eq 2" $<TARGET_FILE:vfleet-ais>)
endforeach()
add_test(NAME ais_cli_stdin
         COMMAND sh -c "printf '%s\\n' '!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A' 'junk' | \"$0\" decode - 2>/dev/null | grep -q '\"mmsi\":371798000'"
                 $<TARGET_FILE:vfleet-ais>)
add_test(NAME ais_cli_contacts_file
         COMMAND sh -c "printf '%s\\n' '!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A' > \"$1\" && \"$0\" contacts --origin 48.38,-123.39 \"$1\" 2>/dev/null | grep -q '\"mmsi\":371798000'"
                 $<TARGET_FILE:vfleet-ais> ${CMAKE_CURRENT_BINARY_DIR}/ais-cli-contacts.nmea)
set_tests_properties(ais_cli_help ais_cli_decode_help ais_cli_contacts_help ais_cli_no_subcommand
                     ais_cli_unknown_subcommand ais_cli_bad_option ais_cli_missing_file
                     ais_cli_contacts_no_origin ais_cli_contacts_bad_origin ais_cli_contacts_bad_origin_text ais_cli_stdin ais_cli_contacts_file
                     PROPERTIES LABELS unit)
