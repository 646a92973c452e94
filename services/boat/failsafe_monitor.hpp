#pragma once
// The boat's failsafes (common/mission/mission_spec.hpp, Failsafe), decided from what the boat
// hears: the shore's heartbeat, its own state, the contact lists. Pure logic: the readings come
// in, the failsafes that start or end come out.
//
//  lost_shore      no heartbeat for after_s of wall time (the heartbeat's writer may also be
//                  reported gone by the middleware's liveliness; the time counts from the last
//                  heartbeat either way)
//  stale_state     no state for after_s of wall time while physics' heartbeat writer is gone
//                  (liveliness), or, when the run is not lock-step, whether it is or not (in
//                  lock-step a live physics that waits for a peer is not a silent one)
//  stale_contacts  a source's newest list is after_s older (simulated time) than the boat's state
// A trigger whose input was never heard cannot fire: a boat cannot lose what it never had.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/core/clock.hpp"
#include "common/mission/mission_spec.hpp"

namespace vfleet::boat {

struct LinkReadings {
  Clock::TimePoint now;
  std::optional<Clock::TimePoint> shore_heard;  // the last heartbeat
  // The liveliness of the shore's and of physics' heartbeat writers, asked only when a silence is
  // long enough to matter (asking the middleware at every step costs a boat a few per cent).
  std::function<bool()> shore_alive = [] { return true; };
  std::optional<Clock::TimePoint> state_heard;  // the last own state
  std::function<bool()> state_alive = [] { return true; };
  bool lock_step = true;
  std::optional<double> contacts_age_s;  // the stalest source's newest list behind the own state
};

class FailsafeMonitor {
 public:
  struct Change {
    mission::Failsafe failsafe;
    bool entered = true;  // false: it ended
    std::string why;      // e.g. "no heartbeat from the shore for 30.2 s (its writer is gone)"
  };

  // The failsafes to apply (mission::EffectiveFailsafes); those in force end.
  std::vector<Change> Configure(std::vector<mission::Failsafe> failsafes);
  std::vector<Change> Update(const LinkReadings& readings);

  // The failsafe in force for a trigger, or nullptr.
  const mission::Failsafe* Active(mission::FailsafeTrigger trigger) const;
  // "lost_shore" or "stale_contacts,lost_shore"; "" when none.
  std::string ActiveNames() const;

 private:
  struct Entry {
    mission::Failsafe failsafe;
    bool active = false;
  };
  std::vector<Entry> entries_;
};

}  // namespace vfleet::boat
