find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(vfleet_catch_main STATIC unit/catch_main.cpp)
target_link_libraries(vfleet_catch_main PUBLIC Catch2::Catch2)

add_subdirectory(unit)
add_subdirectory(cli)
if(TARGET vfleet-launch)
  add_subdirectory(integration)
endif()
if(VFLEET_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
