#include "services/shore/shore_station.hpp"

#include <algorithm>
#include <cstdio>
#include <thread>

#include "services/common/service_support.hpp"

namespace vfleet::shore {
namespace {

const char* ModeName(msgs::BoatMode m) {
  switch (m) {
    case msgs::BoatMode::kIdle: return "idle";
    case msgs::BoatMode::kAuto: return "auto";
    case msgs::BoatMode::kStopped: return "stopped";
    case msgs::BoatMode::kHome: return "home";
    case msgs::BoatMode::kAborted: return "aborted";
  }
  return "?";
}

}  // namespace

ShoreStation::ShoreStation(transport::Bus& bus)
    : bus_(bus),
      missions_out_(transport::MakeWriter(bus, transport::kMissionTopic)),
      commands_out_(transport::MakeWriter(bus, transport::kFleetCommandTopic)),
      status_in_(transport::MakeReader(bus, transport::kBoatStatusTopic)),
      clock_in_(transport::MakeReader(bus, transport::kRunStateTopic)) {}

void ShoreStation::Update(std::ostream* out) {
  for (auto& c : clock_in_->Take()) finished_ = finished_ || c.finished;
  for (auto& s : status_in_->Take()) {
    auto it = fleet_.find(s.vehicle_id);
    if (out) {
      const bool known = it != fleet_.end();
      const msgs::BoatStatus* old = known ? &it->second.status : nullptr;
      char t[32];
      std::snprintf(t, sizeof t, "t=%.1f s", static_cast<double>(s.stamp_ns) * 1e-9);
      if (!known) *out << t << " " << s.vehicle_id << " is up (mode " << ModeName(s.mode) << ")\n";
      if (!known || old->mission_revision != s.mission_revision) {
        if (s.mission_revision) *out << t << " " << s.vehicle_id << " runs mission '" << s.mission_name << "' revision " << s.mission_revision << "\n";
      }
      if ((!known || old->rejected_revision != s.rejected_revision) && s.rejected_revision) {
        *out << t << " " << s.vehicle_id << " REJECTED revision " << s.rejected_revision << ": " << s.rejection << "\n";
      }
      if (known && !s.phase.empty() && old->phase != s.phase) *out << t << " " << s.vehicle_id << " phase '" << s.phase << "'\n";
      if (known && old->mode != s.mode) *out << t << " " << s.vehicle_id << " mode " << ModeName(s.mode) << "\n";
      out->flush();
    }
    const std::string id = s.vehicle_id;  // before the move: `a[k] = move(v)` evaluates v first
    fleet_[id] = {std::move(s), std::chrono::steady_clock::now()};
  }
}

bool ShoreStation::Spin(std::chrono::milliseconds max_wait, std::ostream* out) {
  bus_.Wait(max_wait);
  Update(out);
  return !finished_;
}

std::map<std::string, std::uint32_t> ShoreStation::Push(std::vector<msgs::Mission> missions,
                                                         std::chrono::milliseconds learn_for) {
  // Learn what the boats already run (their statuses are transient local), so that a new
  // revision is higher than anything a boat has accepted or refused.
  // A boat's status may take a moment to arrive after discovery: wait (up to learn_for) until
  // every addressed boat has been heard from, then a little longer for stragglers.
  const auto until = std::chrono::steady_clock::now() + learn_for;
  const auto all_heard = [&] {
    for (const auto& m : missions) {
      if (!fleet_.count(m.vehicle_id)) return false;
    }
    return true;
  };
  while (std::chrono::steady_clock::now() < until && !all_heard() && !service::StopRequested()) {
    bus_.Wait(std::chrono::milliseconds(20));
    Update(nullptr);
  }
  const auto settle = std::chrono::steady_clock::now() + std::chrono::milliseconds(200);
  while (std::chrono::steady_clock::now() < settle) {
    bus_.Wait(std::chrono::milliseconds(20));
    Update(nullptr);
  }
  std::map<std::string, std::uint32_t> sent;
  for (auto& m : missions) {
    std::uint32_t base = 0;
    if (auto it = fleet_.find(m.vehicle_id); it != fleet_.end()) {
      base = std::max(it->second.status.mission_revision, it->second.status.rejected_revision);
    }
    m.revision = std::max(base, m.revision) + 1;
    if (Result<bool> r = missions_out_->Write(m); !r) {
      service::Log("vfleet-shore", "mission for " + m.vehicle_id + " not sent: " + ToString(r.errors()));
      continue;
    }
    sent[m.vehicle_id] = m.revision;
  }
  return sent;
}

std::vector<std::string> ShoreStation::AwaitAcks(const std::map<std::string, std::uint32_t>& sent,
                                                 std::chrono::milliseconds timeout, std::ostream& out) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::vector<std::string> waiting;
  for (;;) {
    Update(nullptr);
    waiting.clear();
    for (const auto& [id, revision] : sent) {
      auto it = fleet_.find(id);
      const bool answered = it != fleet_.end() && (it->second.status.mission_revision >= revision ||
                                                   it->second.status.rejected_revision >= revision);
      if (!answered) waiting.push_back(id);
    }
    if (waiting.empty() || std::chrono::steady_clock::now() >= deadline || service::StopRequested()) break;
    bus_.Wait(std::chrono::milliseconds(50));
  }
  for (const auto& [id, revision] : sent) {
    auto it = fleet_.find(id);
    if (it == fleet_.end()) continue;
    const msgs::BoatStatus& s = it->second.status;
    if (s.mission_revision >= revision) out << id << ": acknowledged mission '" << s.mission_name << "' revision " << revision << "\n";
    else if (s.rejected_revision >= revision) out << id << ": REJECTED revision " << revision << ": " << s.rejection << "\n";
  }
  for (const auto& id : waiting) out << id << ": no acknowledgement of revision " << sent.at(id) << "\n";
  return waiting;
}

void ShoreStation::Command(const std::string& target, msgs::FleetCommandKind kind, const std::string& argument) {
  msgs::FleetCommand c;
  c.target = target;
  c.sequence = ++command_sequence_;
  c.kind = kind;
  c.argument = argument;
  if (Result<bool> r = commands_out_->Write(c); !r) service::Log("vfleet-shore", "command not sent: " + ToString(r.errors()));
}

std::size_t ShoreStation::connected_writers() const { return static_cast<std::size_t>(status_in_->matched_writers()); }
std::size_t ShoreStation::command_readers() const { return static_cast<std::size_t>(commands_out_->matched_readers()); }

void ShoreStation::PrintTable(std::ostream& out) const {
  char line[256];
  std::snprintf(line, sizeof line, "%-11s %-8s %-16s %-20s %8s %12s  %s\n", "boat", "mode", "phase", "mission",
                "revision", "last seen", "rejected");
  out << line;
  for (const auto& [id, seen] : fleet_) {
    const msgs::BoatStatus& s = seen.status;
    char ago[32];  // the status's own (simulation) time: a cached status is not a fresh one
    std::snprintf(ago, sizeof ago, "t=%.1f s", static_cast<double>(s.stamp_ns) * 1e-9);
    std::snprintf(line, sizeof line, "%-11s %-8s %-16s %-20s %8u %12s  %s\n", id.c_str(), ModeName(s.mode),
                  s.phase.c_str(), s.mission_name.c_str(), s.mission_revision, ago,
                  s.rejected_revision ? (std::to_string(s.rejected_revision) + ": " + s.rejection).c_str() : "");
    out << line;
  }
  if (fleet_.empty()) out << "(no boat has reported)\n";
}

}  // namespace vfleet::shore
