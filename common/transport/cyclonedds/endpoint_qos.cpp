#include "common/transport/cyclonedds/endpoint_qos.hpp"

#include <stdexcept>
#include <string>

namespace vfleet::transport::cyclonedds {
namespace {

// How long a reliable write may block on a full writer history before it fails.
constexpr dds_duration_t kMaxBlockingTime = DDS_SECS(1);

QosPtr Common(const Qos& qos) {
  if (qos.history_depth < 1) {
    throw std::invalid_argument("topic QoS: history_depth must be >= 1, not " + std::to_string(qos.history_depth));
  }
  QosPtr out(dds_create_qos());
  dds_qset_reliability(out.get(),
                       qos.reliability == Reliability::kReliable ? DDS_RELIABILITY_RELIABLE
                                                                 : DDS_RELIABILITY_BEST_EFFORT,
                       kMaxBlockingTime);
  dds_qset_durability(out.get(), qos.durability == Durability::kTransientLocal ? DDS_DURABILITY_TRANSIENT_LOCAL
                                                                              : DDS_DURABILITY_VOLATILE);
  dds_qset_history(out.get(), DDS_HISTORY_KEEP_LAST, qos.history_depth);
  dds_qset_resource_limits(out.get(), kMaxInstances * qos.history_depth, kMaxInstances, qos.history_depth);
  if (qos.liveliness_lease_ms > 0) {
    dds_qset_liveliness(out.get(), DDS_LIVELINESS_AUTOMATIC, DDS_MSECS(qos.liveliness_lease_ms));
  }
  return out;
}

}  // namespace

QosPtr MakeWriterQos(const Qos& qos) {
  QosPtr out = Common(qos);
  // What a late joiner is replayed: Cyclone replays durability_service history, whose default is
  // KEEP_LAST 1, not the writer's history (docs/dds.md §2).
  dds_qset_durability_service(out.get(), 0, DDS_HISTORY_KEEP_LAST, qos.history_depth, DDS_LENGTH_UNLIMITED,
                              DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  return out;
}

QosPtr MakeReaderQos(const Qos& qos) { return Common(qos); }

}  // namespace vfleet::transport::cyclonedds
