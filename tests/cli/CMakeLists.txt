# Command-line tests: the installed programs as a user runs them (Python 3, standard library only).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME "cli: vfleet-field eval agrees with an independent reference on random trees"
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/field_eval_reference.py $<TARGET_FILE:vfleet-field> 300)
add_test(NAME "cli: vfleet-field exit codes, messages and outputs"
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/field_cli_test.py $<TARGET_FILE:vfleet-field>
                 ${PROJECT_SOURCE_DIR}/deploy/examples/fields)
set_tests_properties("cli: vfleet-field eval agrees with an independent reference on random trees"
                     "cli: vfleet-field exit codes, messages and outputs" PROPERTIES LABELS cli)
add_test(NAME "cli: vfleet-field sim tracks, plots and refusals"
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/field_sim_test.py $<TARGET_FILE:vfleet-field>
                 ${PROJECT_SOURCE_DIR}/deploy/examples/sim)
set_tests_properties("cli: vfleet-field sim tracks, plots and refusals" PROPERTIES LABELS cli)
add_test(NAME "cli: vfleet-ais exit codes, messages and outputs"
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/ais_cli_test.py $<TARGET_FILE:vfleet-ais>
                 $<TARGET_FILE:ais_gpsdecode_compare> ${PROJECT_SOURCE_DIR}/tests/data/ais)
set_tests_properties("cli: vfleet-ais exit codes, messages and outputs" PROPERTIES LABELS cli)
# Every program, so only where the services are built.
if(TARGET vfleet-launch)
add_test(NAME "cli: every program refuses a number option that is not a finite number in range"
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/number_options_test.py ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR}/tests/integration/scenarios/two-boats-cross.yaml)
set_tests_properties("cli: every program refuses a number option that is not a finite number in range"
                     PROPERTIES LABELS cli)
add_test(NAME "cli: vfleet-launch --check prints the run it would start and starts nothing"
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/launch_check_test.py $<TARGET_FILE:vfleet-launch>)
set_tests_properties("cli: vfleet-launch --check prints the run it would start and starts nothing" PROPERTIES LABELS cli)
endif()
