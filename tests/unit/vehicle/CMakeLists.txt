vfleet_catch_test(vehicle_tests
  SOURCES wind_test.cpp sailboat_model_test.cpp motorboat_model_test.cpp
          sailboat_controller_test.cpp motorboat_controller_test.cpp closed_loop_test.cpp vessel_test.cpp
          controller_tuning_test.cpp
  DEPS vfleet_vehicle vfleet_field)
