#pragma once
// Writer and reader QoS for a topic of topics.hpp, chosen to match the Fast DDS backend's on the
// wire (docs/dds.md §2): same reliability, durability, history; XCDR1 (Cyclone's default
// writer representation, the only one Fast DDS 2.9 speaks).

#include <dds/dds.h>

#include <memory>

#include "common/transport/topics.hpp"

namespace vfleet::transport::cyclonedds {

// Keyed topics hold one instance per vehicle (or source), as in the Fast DDS backend.
inline constexpr std::int32_t kMaxInstances = 1024;

struct QosDeleter {
  void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

QosPtr MakeWriterQos(const Qos& qos);
QosPtr MakeReaderQos(const Qos& qos);

}  // namespace vfleet::transport::cyclonedds
