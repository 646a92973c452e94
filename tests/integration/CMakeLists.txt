# Integration tests: real processes over DDS (this build's backend) on loopback
# (tests/integration/fleet_test.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(fleet_cases avoid push_and_reject late_boat deterministic contact_range bad_profile loopback_only ais_feeds ais_simulated
               start_timeout view_refused ais_refused in_process discovery_server)
# Only Fast DDS has a discovery server (a Cyclone build's discovery_server checks that it refuses one).
if(VFLEET_DDS STREQUAL "fastdds")
  list(APPEND fleet_cases lan_netns_discovery_server)
endif()
foreach(case ${fleet_cases})
  set(name "integration: ${case}")
  add_test(NAME "${name}"
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/fleet_test.py ${CMAKE_BINARY_DIR}/bin
                   ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-runs ${case})
  # RUN_SERIAL: the fleet tests each start a dozen processes on a 2-core machine.
  set_tests_properties("${name}" PROPERTIES LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)
endforeach()

# Faults: processes killed for real (tests/integration/fault_test.py).
foreach(case "kill physics" "kill ais" "kill shore" "kill boat" lost_shore stale_contacts many_contacts sigterm boat_gone
        launcher_killed pushed_mission)
  string(REPLACE " " ";" args "${case}")
  set(name "integration: faults ${case}")
  add_test(NAME "${name}"
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/fault_test.py ${CMAKE_BINARY_DIR}/bin
                   ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-runs ${args})
  set_tests_properties("${name}" PROPERTIES LABELS "integration;faults" TIMEOUT 600 RUN_SERIAL TRUE)
endforeach()

# DDS Security: keystores from vfleet-keys, attacks on a secure fleet, refused certificates
# (tests/integration/security_test.py).
foreach(case fleet replay certificates contact_range)
  set(name "integration: security ${case}")
  add_test(NAME "${name}"
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/security_test.py ${CMAKE_BINARY_DIR}/bin
                   ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-runs ${case})
  set_tests_properties("${name}" PROPERTIES LABELS "integration;security" SKIP_RETURN_CODE 77 TIMEOUT 600
                                            RUN_SERIAL TRUE ENVIRONMENT "VFLEET_DDS=${VFLEET_DDS}")
endforeach()

# Recordings: run.mcap of real runs, checked by an independent MCAP reader (Node.js, tests/js/),
# replayed, cut short by SIGKILL, corrupted (tests/integration/record_test.py).
foreach(case lockstep killed republish bad_input)
  set(name "integration: record ${case}")
  add_test(NAME "${name}"
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/record_test.py ${CMAKE_BINARY_DIR}/bin
                   ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-runs/record ${case})
  set_tests_properties("${name}" PROPERTIES LABELS "integration;record" TIMEOUT 600 RUN_SERIAL TRUE)
endforeach()

# The live view: a real fleet, a real headless Chromium, the replay of the run (view_test.py).
add_test(NAME "integration: view live and replay"
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/view_test.py ${CMAKE_BINARY_DIR}/bin
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-runs/view)
set_tests_properties("integration: view live and replay" PROPERTIES LABELS "integration;view" TIMEOUT 600 RUN_SERIAL TRUE)

# A fleet whose processes come from both backends' builds (VFLEET_INTEROP_BUILD, tests/CMakeLists.txt).
# lan_netns: the same across two network namespaces joined by a veth pair, on the LAN profiles.
if(VFLEET_INTEROP_BUILD)
  foreach(case mixed_vendors lan_netns)
    add_test(NAME "integration: ${case}"
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/fleet_test.py ${CMAKE_BINARY_DIR}/bin
                     ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-runs ${case} ${VFLEET_INTEROP_BUILD}/bin)
    set_tests_properties("integration: ${case}" PROPERTIES
                         LABELS "integration;interop" SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)
  endforeach()
  add_test(NAME "integration: security mixed"
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/security_test.py ${CMAKE_BINARY_DIR}/bin
                   ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-runs mixed ${VFLEET_INTEROP_BUILD}/bin)
  set_tests_properties("integration: security mixed" PROPERTIES LABELS "integration;interop;security" TIMEOUT 300)
endif()

# The paper's experiments (Fig. 5-7) as scenarios: tests/integration/paper_test.py.
foreach(case circle obstacle sailboats)
  set(name "integration: paper ${case}")
  add_test(NAME "${name}"
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/paper_test.py ${CMAKE_BINARY_DIR}/bin
                   ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-runs ${case})
  set_tests_properties("${name}" PROPERTIES LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)
endforeach()

# Predictive avoidance under the passing rules, one encounter per rule, and a dead end escaped
# (tests/integration/encounter_test.py).
foreach(case head_on crossing overtaking obstacle_5mps in_irons tack_choice intent)
  set(name "integration: encounter ${case}")
  add_test(NAME "${name}"
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/encounter_test.py ${CMAKE_BINARY_DIR}/bin
                   ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-runs ${case})
  set_tests_properties("${name}" PROPERTIES LABELS integration TIMEOUT 600 RUN_SERIAL TRUE)
endforeach()

# The systemd units as installed (tests/integration/systemd_units_test.py).
add_test(NAME "integration: systemd units"
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/systemd_units_test.py ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-runs)
set_tests_properties("integration: systemd units" PROPERTIES LABELS integration TIMEOUT 300 RUN_SERIAL TRUE)
