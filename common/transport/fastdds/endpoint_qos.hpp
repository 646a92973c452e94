#pragma once
// DataWriter and DataReader QoS for a topic of topics.hpp. Built from a fresh QoS object, never
// from DATAWRITER_QOS_DEFAULT, so that a default profile in some XML file cannot change them.

#include <cstdint>

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "common/transport/topics.hpp"

namespace vfleet::transport::fastdds {

// Keyed topics hold one instance per vehicle (or source): generously above a fleet's size, since
// Fast DDS's default (10) would silently drop the 11th boat's samples.
inline constexpr std::int32_t kMaxInstances = 1024;

// `max_serialized_size`: the type's bound (TopicDataType::m_typeSize), which picks the memory policy.
eprosima::fastdds::dds::DataWriterQos MakeWriterQos(const Qos& qos, std::uint32_t max_serialized_size);
eprosima::fastdds::dds::DataReaderQos MakeReaderQos(const Qos& qos, std::uint32_t max_serialized_size);

}  // namespace vfleet::transport::fastdds
