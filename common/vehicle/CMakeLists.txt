# Boat models (sailboat, motorboat), their low-level controllers, the two behind one vessel
# interface (vessel.hpp), and the offline closed loop. Pure computation: no middleware, no I/O.
vfleet_library(vfleet_vehicle
  SOURCES wind.cpp sailboat_model.cpp motorboat_model.cpp sailboat_controller.cpp
          motorboat_controller.cpp sailboat_vessel.cpp motorboat_vessel.cpp vessel.cpp closed_loop.cpp
          controller_tuning.cpp
  DEPS vfleet_core vfleet_field Eigen3::Eigen)
