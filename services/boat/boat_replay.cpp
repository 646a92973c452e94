#include "services/boat/boat_replay.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <set>

#include "common/core/clock.hpp"
#include "common/record/mcap_reader.hpp"
#include "common/transport/memory/memory_bus.hpp"
#include "common/transport/raw_bus.hpp"
#include "common/transport/topics.hpp"

namespace vfleet::boat {
namespace {

// What the boat reads, in file order; its own recorded commands are kept apart.
struct Collect final : record::McapVisitor {
  std::map<std::uint16_t, std::string> topics;
  RecordedRun run;
  void OnSchema(const record::McapSchema& s) override {
    if (run.other_contract.empty()) run.other_contract = transport::OtherWireContract(s.name, s.encoding, s.data);
  }
  void OnChannel(const record::McapChannel& c) override { topics[c.id] = c.topic; }
  void OnMessage(const record::McapMessage& m) override {
    const std::string& topic = topics[m.channel_id];
    // Not the statuses: the recorded boat's would be a rival claiming the id.
    static const char* const kInputs[] = {"vf_fleet_state",   "vf_wind",      "vf_contacts",
                                          "vf_boat_contacts", "vf_mission",   "vf_fleet_command",
                                          "vf_run_state",     "vf_heartbeat", "vf_physics_heartbeat"};
    if (topic == transport::kActuatorCommandTopic.name) {
      run.commands.push_back({topic, m.log_time_ns, m.data});
      return;
    }
    for (const char* t : kInputs) {
      if (topic == t) {
        run.inputs.push_back({topic, m.log_time_ns, m.data});
        return;
      }
    }
  }
};

bool Same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The first field in which two answers differ ("" when none), with both values.
std::string Difference(const msgs::ActuatorCommand& recorded, const msgs::ActuatorCommand& replayed) {
  struct Field {
    const char* name;
    double a, b;
  };
  const Field fields[] = {
      {"rudder_rad", recorded.rudder_rad, replayed.rudder_rad},
      {"sheet_rad", recorded.sheet_rad, replayed.sheet_rad},
      {"thrust_n", recorded.thrust_n, replayed.thrust_n},
      {"steering_rad", recorded.steering_rad, replayed.steering_rad},
      {"motor_on", recorded.motor_on ? 1.0 : 0.0, replayed.motor_on ? 1.0 : 0.0},
      {"answered_x_m", recorded.answered_x_m, replayed.answered_x_m},
      {"answered_y_m", recorded.answered_y_m, replayed.answered_y_m},
      {"answered_heading_rad", recorded.answered_heading_rad, replayed.answered_heading_rad},
      {"answered_surge_mps", recorded.answered_surge_mps, replayed.answered_surge_mps},
      {"answered_sway_mps", recorded.answered_sway_mps, replayed.answered_sway_mps},
      {"answered_yaw_rate_radps", recorded.answered_yaw_rate_radps, replayed.answered_yaw_rate_radps},
      {"has_intent", recorded.has_intent ? 1.0 : 0.0, replayed.has_intent ? 1.0 : 0.0},
      {"intent_vx_mps", recorded.intent_vx_mps, replayed.intent_vx_mps},
      {"intent_vy_mps", recorded.intent_vy_mps, replayed.intent_vy_mps},
  };
  for (const auto& f : fields) {
    if (!Same(f.a, f.b)) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s recorded %.9g, replayed %.9g (difference %.3g)", f.name, f.a, f.b, f.b - f.a);
      return buf;
    }
  }
  return {};
}

// A writer on the feeding side for each input topic, taking the recorded bytes; of the boats'
// own contact lists, those of boat `id` only, in its partition.
class Feeder {
 public:
  Feeder(transport::Bus& bus, const std::string& id) : id_(id) {
    Add(bus, transport::kFleetStateTopic);
    Add(bus, transport::kWindTopic);
    Add(bus, transport::kContactListTopic);
    Add<msgs::ContactList>(bus, transport::BoatContactsTopicOf(id_),
                           [this](const msgs::ContactList& l) { return l.recipient_id == id_; });
    Add(bus, transport::kMissionTopic);
    Add(bus, transport::kFleetCommandTopic);
    Add(bus, transport::kRunStateTopic);
    Add(bus, transport::kShoreHeartbeatTopic);
    Add(bus, transport::kPhysicsHeartbeatTopic);
  }
  Result<bool> Feed(const RecordedSample& r) { return feed_.at(r.topic)(r.cdr); }

 private:
  template <typename T>
  void Add(transport::Bus& bus, const transport::Topic<T>& topic, std::function<bool(const T&)> wanted = {}) {
    std::shared_ptr<transport::Writer<T>> writer = transport::MakeWriter(bus, topic);
    feed_[std::string(topic.name)] = [writer, wanted](const std::vector<std::uint8_t>& cdr) -> Result<bool> {
      auto value = transport::DecodeCdr<T>(cdr);
      if (!value) return value.errors();
      if (wanted && !wanted(*value)) return true;
      return writer->Write(*value);
    };
  }
  std::string id_;  // the partition of the boat's own lists: outlives their writer's creation
  std::map<std::string, std::function<Result<bool>(const std::vector<std::uint8_t>&)>> feed_;
};

}  // namespace

Result<RecordedRun> ReadRecordedRun(const std::string& file) {
  Collect collect;
  auto report = record::ReadMcap(file, collect);
  if (!report) return report.errors();
  collect.run.file = file;
  collect.run.truncated = report->truncated;
  return std::move(collect.run);
}

namespace {
// What a decoding error says, and why the recording may not decode here.
std::string Undecodable(const RecordedRun& run, const Errors& errors) {
  return ToString(errors) + (run.other_contract.empty() ? "" : "; " + run.other_contract);
}
}  // namespace

Result<vehicle::VesselKind> RecordedKind(const RecordedRun& run, const std::string& id) {
  std::string undecodable;
  std::set<std::string> boats;  // the recording's, for the error that names none of them
  for (const auto& r : run.inputs) {
    if (r.topic != transport::kFleetStateTopic.name) continue;
    auto fleet = transport::DecodeCdr<msgs::FleetState>(r.cdr);
    if (!fleet) {
      if (undecodable.empty()) undecodable = Undecodable(run, fleet.errors());
      continue;
    }
    for (const auto& s : fleet->states) {
      if (s.vehicle_id == id) return s.kind;
      boats.insert(s.vehicle_id);
    }
  }
  if (!undecodable.empty()) return Error{run.file, "its fleet states do not decode: " + undecodable};
  std::string known;
  for (const auto& b : boats) known += (known.empty() ? "" : ", ") + b;
  return Error{run.file, "holds no state of boat '" + id + "'" +
                             (known.empty() ? std::string(" (no fleet state at all)") : " (its boats: " + known + ")")};
}

Result<double> RecordedContactRange(const RecordedRun& run, const std::string& id) {
  for (const auto& r : run.inputs) {
    if (r.topic != transport::kBoatContactsTopic.name) continue;
    auto list = transport::DecodeCdr<msgs::ContactList>(r.cdr);
    if (!list) return Error{run.file, "a boat's own contact list does not decode: " + Undecodable(run, list.errors())};
    if (list->recipient_id != id) continue;
    if (!(list->range_m > 0 && list->range_m <= 1e6)) {
      return Error{run.file, "boat '" + id + "'s contact list of step " + std::to_string(list->step) +
                                 " gives no usable range (" + std::to_string(list->range_m) + " m)"};
    }
    return list->range_m;
  }
  return 0.0;
}

int ReplayBoat(const RecordedRun& rec, const BoatConfig& boat, std::ostream& out) {
  BoatConfig config = boat;
  const std::string who = "vfleet-boat --replay: ";
  const std::string& file = rec.file;
  if (!rec.truncated.empty()) out << who << file << ": " << rec.truncated << "; replaying what it holds\n";

  // The recorded answers of this boat, the first per step (a step asked again is answered alike).
  std::map<std::uint64_t, msgs::ActuatorCommand> recorded;
  for (const auto& c : rec.commands) {
    auto command = transport::DecodeCdr<msgs::ActuatorCommand>(c.cdr);
    if (!command) {
      out << who << file << ": a recorded command does not decode: " << Undecodable(rec, command.errors()) << "\n";
      return 2;
    }
    if (command->vehicle_id == config.id) recorded.emplace(command->step, *command);
  }
  if (recorded.empty()) {
    out << who << file << " holds no command of boat '" << config.id << "' to compare with\n";
    return 2;
  }

  // A run with a contact range sent the boat lists of its own: it reads those, cut as they say
  // (or at --contact-range). A run without one has none such, so a range cannot be replayed.
  auto range = RecordedContactRange(rec, config.id);
  if (!range) {
    out << who << ToString(range.errors()) << "\n";
    return 2;
  }
  if (config.contacts.range_m > 0 && *range <= 0) {
    out << who << "--contact-range: " << file << " holds no contact list of boat '" << config.id
        << "'s own (its run had no contact range), so the boat would hear nothing; leave the option out\n";
    return 2;
  }
  if (config.contacts.range_m <= 0) config.contacts.range_m = *range;

  transport::memory::MemoryDomain domain;
  auto feeder_bus = domain.Join("replay");
  auto boat_bus = domain.Join("boat-" + config.id);
  Feeder feeder(*feeder_bus, config.id);
  auto answers = transport::MakeReader(*feeder_bus, transport::CommandTopicOf(config.id));
  ManualClock clock;
  config.instance = 1;
  BoatNode node(config, *boat_bus, clock);
  std::map<std::uint64_t, msgs::ActuatorCommand> replayed;
  const std::uint64_t t0 = rec.inputs.empty() ? 0 : rec.inputs.front().log_time_ns;
  std::uint64_t now = t0;
  bool running = true;
  std::string error;
  const auto feed = [&](const RecordedSample& r) {
    if (r.log_time_ns > now) {
      clock.Advance(std::chrono::nanoseconds(r.log_time_ns - now));
      now = r.log_time_ns;
    }
    auto fed = feeder.Feed(r);
    if (!fed) {
      error = r.topic + " sample at receive time " + std::to_string(r.log_time_ns) + ": " + Undecodable(rec, fed.errors());
      return;
    }
    running = node.Spin(std::chrono::nanoseconds(0));
    for (const auto& c : answers->Take()) replayed.emplace(c.step, c);
  };
  for (const auto& r : rec.inputs) {
    if (!running || !error.empty()) break;
    feed(r);
  }
  if (!error.empty()) {
    out << who << file << ": " << error << "\n";
    return 2;
  }

  std::size_t differing = 0, missing = 0;
  std::string first;
  for (const auto& [step, want] : recorded) {
    auto got = replayed.find(step);
    std::string why;
    if (got == replayed.end()) {
      ++missing;
      why = "the replayed controller did not answer it";
    } else {
      why = Difference(want, got->second);
      if (!why.empty()) ++differing;
    }
    if (!why.empty() && first.empty()) {
      char t[48];
      std::snprintf(t, sizeof t, "step %llu (t=%.1f s)", static_cast<unsigned long long>(step),
                    static_cast<double>(want.stamp_ns) * 1e-9);
      first = std::string(t) + ": " + why;
    }
  }
  const auto steps = std::to_string(recorded.begin()->first) + ".." + std::to_string(recorded.rbegin()->first);
  if (first.empty()) {
    out << "vfleet-boat --replay " << config.id << ": " << recorded.size() << " commands (steps " << steps
        << ") replayed: identical\n";
    return 0;
  }
  out << "vfleet-boat --replay " << config.id << ": " << recorded.size() << " commands (steps " << steps
      << ") replayed: they differ from " << first << "\n  " << differing << " steps differ";
  if (missing > 0) out << ", " << missing << " not answered";
  out << "\n";
  return 1;
}

}  // namespace vfleet::boat
