# Basics shared by every module: Result/Error, angles, the local frame (GeographicLib).
vfleet_library(vfleet_core SOURCES local_frame.cpp DEPS Eigen3::Eigen)
target_include_directories(vfleet_core SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(vfleet_core PRIVATE ${GeographicLib_LIBRARIES})
