# The paper's vector fields: spec -> validate -> compile -> immutable tree. No middleware here.
vfleet_library(vfleet_field
  SOURCES kinds.cpp spec.cpp validate.cpp yaml_codec.cpp compile.cpp interpret.cpp
  DEPS vfleet_config vfleet_core Eigen3::Eigen)
target_link_libraries(vfleet_field PRIVATE yaml-cpp)
