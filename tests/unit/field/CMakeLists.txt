vfleet_catch_test(field_tests
  SOURCES atoms_test.cpp ops_test.cpp live_nodes_test.cpp encounter_test.cpp paper_claims_test.cpp yaml_codec_test.cpp validate_test.cpp
  DEPS vfleet_field)
target_compile_definitions(field_tests PRIVATE VFLEET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
