# vfleet-record: the recorder (raw DDS endpoints into MCAP) and its readers (info, export);
# vfleet-replay: a recording published again.
vfleet_library(vfleet_recording SOURCES wire_topics.cpp csv_rows.cpp mcap_recorder.cpp republisher.cpp
               DEPS vfleet_record vfleet_transport vfleet_msgs vfleet_service_support)
vfleet_executable(vfleet-record SOURCES main.cpp DEPS vfleet_recording vfleet_service_support CLI11::CLI11)
vfleet_executable(vfleet-replay SOURCES replay_main.cpp DEPS vfleet_recording vfleet_service_support CLI11::CLI11)
