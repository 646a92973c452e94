# The MCAP writer and reader (common/record/): round trips, a file cut at every length, corruption.
vfleet_catch_test(record_tests SOURCES mcap_test.cpp DEPS vfleet_record)
