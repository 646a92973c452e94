#include "services/boat/failsafe_monitor.hpp"

#include <cstdio>

#include "common/mission/validate_mission.hpp"

namespace vfleet::boat {
namespace {

double Seconds(Clock::Duration d) { return std::chrono::duration<double>(d).count(); }

std::string Fixed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// Whether the trigger's condition holds now; and why, in `why` when asked (the text is made only
// for a change, not at every step).
bool Holds(const mission::Failsafe& f, const LinkReadings& r, std::string* why = nullptr) {
  switch (f.trigger) {
    case mission::FailsafeTrigger::kLostShore: {
      if (!r.shore_heard) return false;
      const double silent = Seconds(r.now - *r.shore_heard);
      if (why) {
        *why = "no heartbeat from the shore for " + Fixed(silent) + " s" +
               (r.shore_alive() ? "" : " (its writer is gone)");
      }
      return silent >= f.after_s;
    }
    case mission::FailsafeTrigger::kStaleState: {
      if (!r.state_heard) return false;
      const double silent = Seconds(r.now - *r.state_heard);
      if (silent < f.after_s) return false;
      const bool alive = r.state_alive();
      if (r.lock_step && alive) return false;
      if (why) *why = "no state of its own for " + Fixed(silent) + " s" + (alive ? "" : " (physics' writer is gone)");
      return true;
    }
    case mission::FailsafeTrigger::kStaleContacts: {
      if (!r.contacts_age_s) return false;
      if (why) *why = "the newest contact list is " + Fixed(*r.contacts_age_s) + " s old";
      return *r.contacts_age_s >= f.after_s;
    }
  }
  return false;
}

}  // namespace

std::vector<FailsafeMonitor::Change> FailsafeMonitor::Configure(std::vector<mission::Failsafe> failsafes) {
  std::vector<Change> ended;
  for (const auto& e : entries_) {
    if (e.active) ended.push_back({e.failsafe, false, "the mission changed"});
  }
  entries_.clear();
  for (auto& f : failsafes) entries_.push_back({std::move(f), false});
  return ended;
}

std::vector<FailsafeMonitor::Change> FailsafeMonitor::Update(const LinkReadings& readings) {
  std::vector<Change> changes;
  for (auto& e : entries_) {
    const bool holds = Holds(e.failsafe, readings);
    if (holds != e.active) {
      e.active = holds;
      std::string why = "back";
      if (holds) Holds(e.failsafe, readings, &why);
      changes.push_back({e.failsafe, holds, why});
    }
  }
  return changes;
}

const mission::Failsafe* FailsafeMonitor::Active(mission::FailsafeTrigger trigger) const {
  for (const auto& e : entries_) {
    if (e.active && e.failsafe.trigger == trigger) return &e.failsafe;
  }
  return nullptr;
}

std::string FailsafeMonitor::ActiveNames() const {
  std::string out;
  for (const auto& e : entries_) {
    if (!e.active) continue;
    if (!out.empty()) out += ',';
    out += mission::FailsafeName(e.failsafe.trigger);
  }
  return out;
}

}  // namespace vfleet::boat
