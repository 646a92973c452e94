# The wire contract as plain C++ values, and the field tree's wire form. No middleware here.
vfleet_library(vfleet_msgs SOURCES field_tree.cpp DEPS vfleet_field vfleet_core)
