#pragma once
// The in-process bus: every participant made from one MemoryDomain sees the others' samples,
// as DDS participants on one domain id do, with no middleware, no thread and no socket. For unit
// tests of the services' logic (tests/unit/services/); the integration tests run the real thing.
//
// What it keeps of DDS, because the services depend on it:
//  - topics by name, one message type per name (another type: std::invalid_argument), and the
//    wire's bounds (a value beyond one is refused by Write, as a DDS writer refuses it);
//  - reliable delivery, in write order: Write hands the sample to every reader of the topic
//    before it returns (so WaitForAcknowledgments is always true);
//  - transient local durability: a writer keeps the last `history_depth` samples of each
//    instance (instance_key.hpp) and a reader created later receives them, oldest first;
//    volatile topics give a late reader nothing;
//  - matching: every writer of a topic matches every reader of it, its own participant's too;
//  - each reader buffers up to kMaxUnreadSamples (the DDS backends' bound), dropping the oldest
//    and counting it in rejected();
//  - Bus::Wait wakes on data for any reader of that bus.
// Best-effort topics are delivered reliably too: in one process nothing is lost. Time is the
// caller's: services read a Clock (common/core/clock.hpp), the bus has none.
//
// Thread-safe: one mutex per domain orders every delivery.

#include <cstdint>
#include <memory>
#include <string>

#include "common/transport/bus.hpp"
#include "common/transport/unread_samples.hpp"

namespace vfleet::transport::memory {

using transport::kMaxUnreadSamples;

class DomainState;

class MemoryDomain {
 public:
  MemoryDomain();
  ~MemoryDomain();
  MemoryDomain(const MemoryDomain&) = delete;
  MemoryDomain& operator=(const MemoryDomain&) = delete;

  // A new participant. Its writers and readers must not outlive it; the domain may go first.
  std::unique_ptr<Bus> Join(const std::string& participant_name);

  // Samples delivered to readers so far: a test driving several services in one thread advances
  // its clock only once a round of them has delivered nothing new.
  std::uint64_t deliveries() const;

 private:
  std::shared_ptr<DomainState> state_;
};

}  // namespace vfleet::transport::memory
