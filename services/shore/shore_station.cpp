#include "services/shore/shore_station.hpp"

#include <algorithm>
#include <cstdio>

#include "common/mission/mission_digest.hpp"
#include "common/msgs/names.hpp"
#include "services/common/service_support.hpp"

namespace vfleet::shore {

using msgs::ModeName;

ShoreStation::ShoreStation(transport::Bus& bus, Clock& clock, const std::vector<std::string>& boats)
    : bus_(bus),
      clock_(clock),
      missions_out_(transport::MakeWriter(bus, transport::kMissionTopic)),
      commands_out_(transport::MakeWriter(bus, transport::kFleetCommandTopic)),
      heartbeat_(bus, transport::kShoreHeartbeatTopic, "shore", clock),
      status_in_(bus, transport::kBoatStatusTopic, boats, service::LogForeign<msgs::BoatStatus>("vfleet-shore", "a status")),
      clock_in_(transport::MakeReader(bus, transport::kRunStateTopic)),
      command_sequence_(static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                                       std::chrono::system_clock::now().time_since_epoch())
                                                       .count())) {}

void ShoreStation::KeepResume(const msgs::BoatStatus& s) {
  auto it = missions_.find(s.vehicle_id);
  if (it == missions_.end() || s.mission_revision != it->second.revision) return;
  mission::ResumePoint& r = it->second.resume;
  if (r.valid && r.phase_index == s.phase_index && r.phase_since_ns == s.phase_since_ns && r.bound == s.bound &&
      r.motor_stopped == s.motor_stopped) {
    return;
  }
  r = {true, s.phase_index, s.phase_since_ns, s.bound, s.motor_stopped};
  // The same revision: a running boat ignores it; a restarted one (no mission yet) takes it up.
  if (Result<bool> w = missions_out_->Write(it->second); !w) {
    service::Log("vfleet-shore", "mission for " + s.vehicle_id + " not kept: " + ToString(w.errors()));
  }
}

bool ShoreStation::KeepOthersMissions() {
  try {
    missions_in_ = transport::MakeReader(bus_, transport::kMissionTopic);
  } catch (const transport::EndpointRefused& e) {
    service::Log("vfleet-shore", std::string("missions pushed by others are not kept: ") + e.what() +
                                     " (a keystore issued before shore stations read missions: issue it again)");
    return false;
  }
  return true;
}

void ShoreStation::HandOver(std::chrono::milliseconds quiet, std::chrono::milliseconds limit) {
  const auto until = clock_.Now() + limit;
  int matched = missions_out_->matched_readers();
  auto since = clock_.Now();
  while (clock_.Now() < until && clock_.Now() - since < quiet && !service::StopRequested()) {
    Spin(std::chrono::milliseconds(20), nullptr);
    if (const int now = missions_out_->matched_readers(); now != matched) {
      matched = now;
      since = clock_.Now();
    }
  }
  service::AwaitLastAcknowledgments("vfleet-shore", {missions_out_.get()}, service::StopRequested(), "the mission");
}

void ShoreStation::TakeOverAcknowledged(const msgs::BoatStatus& s) {
  auto it = others_.find(s.vehicle_id);
  if (it == others_.end() || s.mission_revision < it->second.revision) return;
  if (s.mission_revision == it->second.revision && s.mission_digest == mission::MissionDigest(it->second.spec)) {
    msgs::Mission& kept = missions_[s.vehicle_id];
    kept = std::move(it->second);
    kept.resume = {};  // KeepResume writes it where the boat stands
    service::Log("vfleet-shore", s.vehicle_id + " acknowledged mission '" + kept.spec.name + "' revision " +
                                     std::to_string(kept.revision) +
                                     " from another shore: kept on the wire from here, so that a restarted " +
                                     s.vehicle_id + " takes it up");
  }
  others_.erase(it);  // acknowledged, or passed by a later revision
}

void ShoreStation::Update(std::ostream* out) {
  heartbeat_.Beat();
  for (auto& c : clock_in_->Take()) finished_ = finished_ || c.finished;
  if (missions_in_) {
    for (auto& m : missions_in_->Take()) {
      // This station's own (it reads its writer too) are at or below what it sent.
      const auto own = missions_.find(m.vehicle_id);
      if (own != missions_.end() && m.revision <= own->second.revision) continue;
      const auto other = others_.find(m.vehicle_id);
      if (other != others_.end() && m.revision <= other->second.revision) continue;
      const std::string id = m.vehicle_id;
      others_[id] = std::move(m);
    }
  }
  for (auto& s : status_in_.Take()) {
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
    TakeOverAcknowledged(s);
    KeepResume(s);
    const std::string id = s.vehicle_id;  // before the move: `a[k] = move(v)` evaluates v first
    fleet_[id] = {std::move(s), clock_.Now()};
  }
}

bool ShoreStation::Spin(std::chrono::milliseconds max_wait, std::ostream* out) {
  bus_.Wait(max_wait);
  Update(out);
  return !finished_;
}

void ShoreStation::LearnFleet(const std::vector<std::string>& ids, std::chrono::milliseconds window,
                              std::chrono::milliseconds under_way) {
  const auto all_heard = [&] {
    for (const auto& id : ids) {
      if (!fleet_.count(id)) return false;
    }
    return true;
  };
  const auto run_under_way = [&] {
    for (const auto& [id, seen] : fleet_) {
      if (seen.status.stamp_ns > 0) return true;
    }
    return false;
  };
  const auto start = clock_.Now();
  const auto until = [&] { return start + (run_under_way() ? std::max(window, under_way) : window); };
  while (clock_.Now() < until() && !all_heard() && !service::StopRequested()) Spin(std::chrono::milliseconds(20), nullptr);
  const auto settle = clock_.Now() + std::chrono::milliseconds(200);
  while (clock_.Now() < settle && !service::StopRequested()) Spin(std::chrono::milliseconds(20), nullptr);
}

Sent ShoreStation::Push(std::vector<msgs::Mission> missions) {
  Update(nullptr);
  Sent sent;
  for (auto& m : missions) {
    std::uint32_t base = 0;
    if (auto it = fleet_.find(m.vehicle_id); it != fleet_.end()) {
      base = std::max(it->second.status.mission_revision, it->second.status.rejected_revision);
    }
    m.revision = std::max(base, m.revision) + 1;
    m.resume = {};
    if (Result<bool> r = missions_out_->Write(m); !r) {
      service::Log("vfleet-shore", "mission for " + m.vehicle_id + " not sent: " + ToString(r.errors()));
      continue;
    }
    sent[m.vehicle_id] = m.revision;
    missions_[m.vehicle_id] = m;
  }
  return sent;
}

Sent ShoreStation::Adopt(std::vector<msgs::Mission> missions, std::vector<std::string>* adopted,
                         std::vector<std::string>* left) {
  Update(nullptr);
  std::vector<msgs::Mission> to_push;
  for (auto& m : missions) {
    auto it = fleet_.find(m.vehicle_id);
    const bool runs_one = it != fleet_.end() && it->second.status.mission_revision > 0;
    const bool runs_it = runs_one && it->second.status.mission_digest == mission::MissionDigest(m.spec);
    if (runs_one && !runs_it) {
      // Someone pushed it another mission meanwhile: what the operator asked for last stands.
      if (left) left->push_back(m.vehicle_id);
      continue;
    }
    if (!runs_it) {
      to_push.push_back(std::move(m));
      continue;
    }
    m.revision = it->second.status.mission_revision;
    missions_[m.vehicle_id] = m;
    KeepResume(it->second.status);  // the sample exists again, where the boat stands
    if (adopted) adopted->push_back(m.vehicle_id);
  }
  return Push(std::move(to_push));
}

std::vector<std::string> ShoreStation::Unanswered(const Sent& sent) const {
  std::vector<std::string> waiting;
  for (const auto& [id, revision] : sent) {
    auto it = fleet_.find(id);
    const bool answered = it != fleet_.end() && (it->second.status.mission_revision >= revision ||
                                                 it->second.status.rejected_revision >= revision);
    if (!answered) waiting.push_back(id);
  }
  return waiting;
}

void ShoreStation::ReportAnswers(const Sent& sent, std::ostream& out) const {
  for (const auto& [id, revision] : sent) {
    auto it = fleet_.find(id);
    const msgs::BoatStatus* s = it == fleet_.end() ? nullptr : &it->second.status;
    if (s && s->mission_revision >= revision) {
      out << id << ": acknowledged mission '" << s->mission_name << "' revision " << revision << "\n";
    } else if (s && s->rejected_revision >= revision) {
      out << id << ": REJECTED revision " << revision << ": " << s->rejection << "\n";
    } else {
      out << id << ": no acknowledgement of revision " << revision << "\n";
    }
  }
  out.flush();  // a log file read while the run goes on
}

std::vector<std::string> ShoreStation::AwaitAcks(const Sent& sent, std::chrono::milliseconds timeout, std::ostream& out) {
  const auto deadline = clock_.Now() + timeout;
  Update(nullptr);
  // A run that ends meanwhile ends the wait: its boats will not answer any more.
  while (!Unanswered(sent).empty() && clock_.Now() < deadline && !finished_ && !service::StopRequested()) {
    Spin(std::chrono::milliseconds(50), nullptr);
  }
  ReportAnswers(sent, out);
  return Unanswered(sent);
}

msgs::FleetCommand ShoreStation::NewCommand(const std::string& target, msgs::FleetCommandKind kind,
                                            const std::string& argument) {
  return msgs::FleetCommand{target, ++command_sequence_, kind, argument};
}

bool ShoreStation::Send(const msgs::FleetCommand& c) {
  Result<bool> r = commands_out_->Write(c);
  if (!r) service::Log("vfleet-shore", "command not sent: " + ToString(r.errors()));
  return static_cast<bool>(r);
}

std::uint64_t ShoreStation::Command(const std::string& target, msgs::FleetCommandKind kind, const std::string& argument) {
  const msgs::FleetCommand c = NewCommand(target, kind, argument);
  Send(c);
  return c.sequence;
}

std::vector<std::string> ShoreStation::CommandAcknowledged(const std::string& target, msgs::FleetCommandKind kind,
                                                           const std::string& argument,
                                                           std::chrono::milliseconds timeout, std::ostream& out) {
  const auto deadline = clock_.Now() + timeout;
  const auto targets = [&] {
    std::vector<std::string> ids;
    if (target != "*") return std::vector<std::string>{target};
    for (const auto& [id, seen] : fleet_) ids.push_back(id);
    return ids;
  };
  const auto unacknowledged = [&](std::uint64_t sequence) {
    std::vector<std::string> waiting;
    for (const auto& id : targets()) {
      auto it = fleet_.find(id);
      if (it == fleet_.end() || it->second.status.command_sequence != sequence) waiting.push_back(id);
    }
    return waiting;
  };
  // The boats' statuses are transient local, but each boat's writer is discovered on its own: the
  // fleet heard grows for a while. The command goes out as soon as one boat is heard (a stop must
  // not wait), and is resent; to every boat it is done only once every status writer matched has
  // been heard, every boat heard has acknowledged, and neither count has grown for kFleetSettle
  // (else the first boat's quick answer would end it with the others never told).
  constexpr std::chrono::milliseconds kFleetSettle{2000};
  std::size_t heard = 0;
  int matched = 0;
  Clock::TimePoint grew = clock_.Now();
  const auto settled = [&] {
    if (target != "*") return true;
    const int writers = status_in_.matched_writers();
    if (fleet_.size() != heard || writers != matched) {
      heard = fleet_.size();
      matched = writers;
      grew = clock_.Now();
    }
    return !fleet_.empty() && static_cast<int>(fleet_.size()) >= matched && clock_.Now() - grew >= kFleetSettle;
  };
  Update(nullptr);
  while ((target == "*" ? fleet_.empty() : !fleet_.count(target)) && clock_.Now() < deadline &&
         !service::StopRequested()) {
    Spin(std::chrono::milliseconds(50), nullptr);
  }
  const msgs::FleetCommand c = NewCommand(target, kind, argument);
  const auto resend_every = std::chrono::milliseconds(500);
  const auto done = [&] { return settled() && unacknowledged(c.sequence).empty(); };
  while (!service::StopRequested() && Send(c)) {
    const auto resend_at = std::min(clock_.Now() + resend_every, deadline);
    while (!done() && clock_.Now() < resend_at && !service::StopRequested()) {
      Spin(std::chrono::milliseconds(20), nullptr);
    }
    if (done() || clock_.Now() >= deadline) break;
  }
  const std::vector<std::string> missing = unacknowledged(c.sequence);
  for (const auto& id : targets()) {
    const bool acked = std::find(missing.begin(), missing.end(), id) == missing.end();
    out << id << ": " << (acked ? "acknowledged" : "no acknowledgement of") << " command '"
        << msgs::CommandName(kind) << (argument.empty() ? "" : " " + argument) << "'\n";
  }
  if (targets().empty()) out << "no boat has reported: nobody to command\n";
  out.flush();
  return targets().empty() ? std::vector<std::string>{target} : missing;
}

void ShoreStation::PrintTable(std::ostream& out) const {
  char line[256];
  std::snprintf(line, sizeof line, "%-11s %-8s %-16s %-20s %8s %12s  %s\n", "boat", "mode", "phase", "mission",
                "revision", "last seen", "rejected");
  out << line;
  for (const auto& [id, seen] : fleet_) {
    const msgs::BoatStatus& s = seen.status;
    char ago[32];  // the status's own (simulation) time: a cached status is not a fresh one
    std::snprintf(ago, sizeof ago, "t=%.1f s", static_cast<double>(s.stamp_ns) * 1e-9);
    // The columns fit the line (every name is bounded on the wire); a refusal's reason, which may
    // be long, goes after them whole.
    std::snprintf(line, sizeof line, "%-11s %-8s %-16s %-20s %8u %12s  ", id.c_str(),
                  std::string(ModeName(s.mode)).c_str(), s.phase.c_str(), s.mission_name.c_str(), s.mission_revision,
                  ago);
    out << line << (s.rejected_revision ? std::to_string(s.rejected_revision) + ": " + s.rejection : std::string())
        << "\n";
  }
  if (fleet_.empty()) out << "(no boat has reported)\n";
}

}  // namespace vfleet::shore
