find_package(Catch2 2 REQUIRED)
include(Catch)

# A build folder of the other DDS backend (e.g. -DVFLEET_INTEROP_BUILD=build when this one is
# build-cyclone): its transport_peer and services then join this build's in the cross-vendor
# tests (tests/unit/transport/interop_test.cpp, the mixed_vendors fleet test).
set(VFLEET_INTEROP_BUILD "" CACHE PATH "Build folder of the other DDS backend, for the cross-vendor tests")
if(VFLEET_INTEROP_BUILD AND NOT EXISTS "${VFLEET_INTEROP_BUILD}/tests/transport_peer")
  message(FATAL_ERROR "VFLEET_INTEROP_BUILD=${VFLEET_INTEROP_BUILD} has no tests/transport_peer: build it first")
endif()

add_library(vfleet_catch_main STATIC unit/catch_main.cpp)
target_link_libraries(vfleet_catch_main PUBLIC Catch2::Catch2)

add_subdirectory(support)
add_subdirectory(unit)
if(VFLEET_BUILD_CORE_TESTS)
  add_subdirectory(cli)
endif()
# Real processes over DDS: not in a build without it.
if(TARGET vfleet-launch AND NOT VFLEET_DDS STREQUAL "none")
  add_subdirectory(integration)
endif()
if(VFLEET_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(VFLEET_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
