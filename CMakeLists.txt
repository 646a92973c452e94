cmake_minimum_required(VERSION 3.25)
project(vfleet VERSION 0.1.0 LANGUAGES CXX)

# Vector-field guidance for marine robot fleets. Sources are listed explicitly in each folder.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(VFLEET_DDS "fastdds" CACHE STRING
    "DDS middleware backend: fastdds, cyclonedds, or none (the core, the services' logic and their unit tests only)")
set_property(CACHE VFLEET_DDS PROPERTY STRINGS fastdds cyclonedds none)
option(VFLEET_BUILD_TESTS "Build the unit and integration tests" ON)
option(VFLEET_BUILD_CORE_TESTS "With the tests: also those of the middleware-free core" ON)
option(VFLEET_BUILD_BENCHMARKS "Build the Google Benchmark programs in tests/bench" ON)
option(VFLEET_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(VFLEET_TEST_BIN_DIR ${CMAKE_BINARY_DIR}/tests)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(VfleetTargets)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# cpp-httplib (vfleet-view): Debian builds it as a library, found through pkg-config.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

if(VFLEET_DDS STREQUAL "fastdds")
  find_package(fastcdr REQUIRED)
  find_package(fastrtps REQUIRED)
elseif(VFLEET_DDS STREQUAL "cyclonedds")
  # idlc generates C; the generated types are compiled as C (idl/CMakeLists.txt).
  enable_language(C)
  find_package(CycloneDDS REQUIRED)
  # The Cyclone backend reads its XML configuration itself to verify it (cyclonedds/config.cpp).
  find_package(tinyxml2 REQUIRED)
elseif(NOT VFLEET_DDS STREQUAL "none")
  message(FATAL_ERROR "VFLEET_DDS must be fastdds, cyclonedds or none, not '${VFLEET_DDS}'")
endif()

if(NOT VFLEET_DDS STREQUAL "none")
  add_subdirectory(idl)
endif()
add_subdirectory(common)
add_subdirectory(services)

# `cmake --install build` (default prefix /usr/local): the programs, the DDS profiles and the
# systemd units of deploy/systemd/ (whose paths assume that prefix), for a boat computer.
install(TARGETS vfleet-boat vfleet-physics vfleet-shore vfleet-ais vfleet-launch vfleet-field vfleet-keys vfleet-record vfleet-replay vfleet-view RUNTIME DESTINATION bin)
# vfleet-view's page, next to the programs (bin/../share/vfleet/web), d3 as npm installed it.
install(FILES services/view/web/index.html services/view/web/view.js services/view/web/view.css
        DESTINATION share/vfleet/web)
install(FILES services/view/web/node_modules/d3/dist/d3.min.js DESTINATION share/vfleet/web/node_modules/d3/dist)
install(DIRECTORY deploy/dds/ DESTINATION share/vfleet/dds FILES_MATCHING PATTERN "*.xml")
install(FILES deploy/systemd/vfleet-boat@.service deploy/systemd/vfleet-shore.service deploy/systemd/vfleet-ais.service
        DESTINATION lib/systemd/system)
install(FILES deploy/systemd/vfleet.env deploy/systemd/boat.env DESTINATION share/vfleet/systemd)
install(FILES README.md DESTINATION share/doc/vfleet)

if(VFLEET_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
