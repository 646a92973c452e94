# DDS Security without the middleware: the roles and their grants, the keystore's layout and its
# checks (OpenSSL). Used by vfleet-keys and, before a participant is made, by the transports.
find_package(OpenSSL REQUIRED)
vfleet_library(vfleet_security
  SOURCES
    roles.cpp
    keystore.cpp
    participant_security.cpp
  DEPS vfleet_msgs vfleet_core OpenSSL::Crypto)
