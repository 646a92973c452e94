add_subdirectory(core)
add_subdirectory(field)
add_subdirectory(vehicle)
add_subdirectory(ais)
