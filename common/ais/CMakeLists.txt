# NMEA 0183 AIVDM/AIVDO decoding into messages and contacts. Pure computation: no middleware, no I/O.
vfleet_library(vfleet_ais
  SOURCES checksum.cpp text_util.cpp tag_block.cpp nmea_sentence.cpp sixbit.cpp reassembler.cpp
          messages/codes.cpp messages/fields.cpp messages/class_a_position.cpp
          messages/static_voyage.cpp messages/class_b_position.cpp messages/aid_to_navigation.cpp
          messages/class_b_static.cpp messages/long_range.cpp
          message.cpp decoder.cpp contacts.cpp encoder.cpp traffic.cpp
  DEPS vfleet_core Eigen3::Eigen)
