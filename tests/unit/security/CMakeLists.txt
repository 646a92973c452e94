# Roles, the keystore's documents and its checks (common/security/, services/keys/): real
# keystores made with Debian's openssl in a scratch folder.
vfleet_catch_test(security_tests SOURCES roles_test.cpp keystore_test.cpp DEPS vfleet_keys vfleet_security)
