# The MCAP writer and reader (common/record/): round trips, a file cut at every length, corruption;
# vfleet-replay's pacing against a bus that counts what its writers are asked.
vfleet_catch_test(record_tests SOURCES mcap_test.cpp republisher_test.cpp DEPS vfleet_record vfleet_recording)
