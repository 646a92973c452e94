#include "common/transport/fastdds/endpoint_qos.hpp"

#include <stdexcept>
#include <string>

namespace vfleet::transport::fastdds {
namespace {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

// Preallocating payloads of the type's bound is right for the small control-loop messages but
// not for a Mission (bounded at tens of MB) or a ContactList: those allocate what they use.
constexpr std::uint32_t kPreallocateUpTo = 16 * 1024;

rtps::MemoryManagementPolicy_t MemoryPolicy(std::uint32_t max_serialized_size) {
  return max_serialized_size <= kPreallocateUpTo ? rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE
                                                 : rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
}

eprosima::fastrtps::Duration_t Millis(int ms);

// The policies writers and readers share: reliability, durability, history and its limits.
template <typename EndpointQos>
void Common(const Qos& qos, std::uint32_t max_serialized_size, EndpointQos& out) {
  if (qos.history_depth < 1) {
    throw std::invalid_argument("topic QoS: history_depth must be >= 1, not " +
                                std::to_string(qos.history_depth));
  }
  out.reliability().kind = qos.reliability == Reliability::kReliable ? dds::RELIABLE_RELIABILITY_QOS
                                                                     : dds::BEST_EFFORT_RELIABILITY_QOS;
  out.durability().kind = qos.durability == Durability::kTransientLocal ? dds::TRANSIENT_LOCAL_DURABILITY_QOS
                                                                        : dds::VOLATILE_DURABILITY_QOS;
  out.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  out.history().depth = qos.history_depth;
  out.resource_limits().max_instances = kMaxInstances;
  out.resource_limits().max_samples_per_instance = qos.history_depth;
  out.resource_limits().max_samples = kMaxInstances * qos.history_depth;
  if (out.resource_limits().allocated_samples > out.resource_limits().max_samples) {
    out.resource_limits().allocated_samples = out.resource_limits().max_samples;
  }
  out.endpoint().history_memory_policy = MemoryPolicy(max_serialized_size);
  // A Fast DDS reader times liveliness by its own requested lease, so both ends set it
  // (docs/dds.md §6.8).
  if (qos.liveliness_lease_ms > 0) {
    out.liveliness().kind = dds::AUTOMATIC_LIVELINESS_QOS;
    out.liveliness().lease_duration = Millis(qos.liveliness_lease_ms);
  }
  // The transport is what the profile verification approved; data sharing would add a second,
  // unverified path through /dev/shm for the plain types (Wind, SimClock).
  out.data_sharing().off();
}

eprosima::fastrtps::Duration_t Millis(int ms) {
  return eprosima::fastrtps::Duration_t(ms / 1000, static_cast<std::uint32_t>(ms % 1000) * 1'000'000U);
}

}  // namespace

dds::DataWriterQos MakeWriterQos(const Qos& qos, std::uint32_t max_serialized_size) {
  dds::DataWriterQos out;
  Common(qos, max_serialized_size, out);
  // What a late joiner is replayed; Cyclone honours it (default depth 1), Fast DDS uses history.
  out.durability_service().history_kind = dds::KEEP_LAST_HISTORY_QOS;
  out.durability_service().history_depth = qos.history_depth;
  // Fast DDS's default is 3 s: a late joiner (or a lost sample's repair) would wait that long for
  // the next heartbeat (docs/dds.md §2).
  out.reliable_writer_qos().times.heartbeatPeriod = Millis(qos.prompt_acknowledgments ? 2 : 100);
  // A heartbeat on every sample makes each reader schedule an ACKNACK on its event thread (two
  // wake-ups and a packet per sample); a nack suppression of 0 fires a timer per reader at each
  // write. Repairs come from the periodic heartbeat instead (docs/dds.md §7).
  out.reliable_writer_qos().disable_heartbeat_piggyback = true;
  out.reliable_writer_qos().times.nackSupressionDuration = eprosima::fastrtps::Duration_t(0, 20'000'000);
  // An idle writer asserts its liveliness twice per lease (a writer needs it below the lease).
  if (qos.liveliness_lease_ms > 0) out.liveliness().announcement_period = Millis(qos.liveliness_lease_ms / 2);
  return out;
}

dds::DataReaderQos MakeReaderQos(const Qos& qos, std::uint32_t max_serialized_size) {
  dds::DataReaderQos out;
  Common(qos, max_serialized_size, out);
  return out;
}

}  // namespace vfleet::transport::fastdds
