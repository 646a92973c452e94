# Helpers that give every vfleet target the same warnings and layout.

function(vfleet_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Woverloaded-virtual)
endfunction()

# vfleet_library(NAME SOURCES... DEPS...) — a static library rooted at the project's top folder,
# so headers are included as "common/field/spec.hpp".
function(vfleet_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  vfleet_warnings(${name})
endfunction()

# vfleet_executable(NAME SOURCES... DEPS...) — a program in build/bin/.
function(vfleet_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  vfleet_warnings(${name})
endfunction()

# vfleet_catch_test(NAME SOURCES... DEPS...) — a Catch2 test program in build/tests/, each
# TEST_CASE registered with ctest on its own. `--warn NoTests` makes a registration that matches
# no test case (a name catch_discover_tests cannot pass through, e.g. one with ';' or ']') fail
# instead of passing with nothing run.
function(vfleet_catch_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE vfleet_catch_main ${ARG_DEPS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${VFLEET_TEST_BIN_DIR})
  vfleet_warnings(${name})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  catch_discover_tests(${name} TEST_PREFIX "${name}: " EXTRA_ARGS --warn NoTests PROPERTIES LABELS "${ARG_LABELS}")
endfunction()
