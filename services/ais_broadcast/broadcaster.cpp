#include "services/ais_broadcast/broadcaster.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "common/ais/nmea_sentence.hpp"
#include "common/core/number_text.hpp"
#include "services/ais/input.hpp"
#include "services/ais_broadcast/contact_priority.hpp"
#include "services/ais_broadcast/contact_range.hpp"
#include "services/common/service_support.hpp"

namespace vfleet::ais_broadcast {
namespace {

ais::ContactTableOptions TableOptions(const scenario::AisConfig& ais) {
  return {static_cast<std::uint64_t>(ais.stale_after_s * 1e9),
          static_cast<std::uint64_t>(std::max(ais.stale_after_s, 900.0) * 1e9)};
}

std::uint64_t NowNs(Clock& clock) {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(clock.Now().time_since_epoch()).count());
}

std::string MmsiId(std::uint32_t mmsi) { return std::to_string(mmsi); }  // 9 digits: fits a key

}  // namespace

Broadcaster::Broadcaster(scenario::Scenario scenario, transport::Bus& bus, std::string source_id, Clock& clock)
    : scenario_(std::move(scenario)),
      bus_(bus),
      clock_(clock),
      source_id_(std::move(source_id)),
      clock_in_(transport::MakeReader(bus, transport::kSimClockTopic)),
      run_in_(transport::MakeReader(bus, transport::kRunStateTopic)),
      fleet_in_(transport::MakeReader(bus, transport::kFleetStateTopic)),
      contacts_out_(transport::MakeWriter(bus, transport::kContactListTopic)),
      logged_(LocalFrame(scenario_.origin), TableOptions(scenario_.ais)),
      heard_(LocalFrame(scenario_.origin), TableOptions(scenario_.ais)) {
  fleet_in_->SetWakes(false);  // the fleet's positions are needed at the next clock tick, not before
  if (scenario_.ais.range_m > 0) {
    service::Log(who_, "each boat gets the contacts within " + ShortNumber(scenario_.ais.range_m) +
                           " m of it in a list of its own");
    for (const auto& b : scenario_.boats) {
      boat_lists_.push_back({b.id, b.start, nullptr, 0});
      // The id lives in the vector's element: the topic's partition must outlive the creation.
      boat_lists_.back().out = transport::MakeWriter(bus, transport::BoatContactsTopicOf(boat_lists_.back().id));
    }
  }
}

std::vector<transport::WriterBase*> Broadcaster::writers() const {
  std::vector<transport::WriterBase*> all{contacts_out_.get()};
  for (const auto& b : boat_lists_) all.push_back(b.out.get());
  return all;
}

Broadcaster::~Broadcaster() {
  if (udp_fd_ >= 0) close(udp_fd_);
}

bool Broadcaster::Open(std::string& error) {
  // Logged traffic is decoded once at the start, as if all of it had just been heard.
  for (const auto& path : scenario_.ais.files) {
    std::string why;
    auto input = ais_cli::Input::Open(path, why);
    if (!input) {
      error = "cannot open AIS file " + why;
      return false;
    }
    std::string line;
    std::size_t n = 0, decoded = 0, rejected = 0;
    // Cut at one more than a sentence may hold, so the decoder rejects an overlong line.
    while (ais_cli::ReadBoundedLine(input->stream(), line, ais::kMaxLineLength + 1)) {
      ais::FeedResult r = decoder_.Feed(line, ++n, 0);
      for (const auto& m : r.messages) logged_.Apply(m);
      decoded += r.messages.size();
      rejected += r.rejections.size();
    }
    ais::FeedResult last = decoder_.Finish();
    for (const auto& m : last.messages) logged_.Apply(m);
    service::Log(who_, path + ": " + std::to_string(decoded) + " messages decoded, " + std::to_string(rejected) +
                           " lines rejected, " + std::to_string(logged_.size()) + " vessels known");
  }
  logged_.Age(0);
  if (scenario_.ais.udp_port > 0) {
    udp_fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<std::uint16_t>(scenario_.ais.udp_port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // loopback only, like everything else
    if (udp_fd_ < 0 || bind(udp_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
      error = "cannot listen on udp 127.0.0.1:" + std::to_string(scenario_.ais.udp_port) + ": " + std::strerror(errno);
      return false;
    }
    service::Log(who_, "listening for NMEA on udp 127.0.0.1:" + std::to_string(scenario_.ais.udp_port));
  }
  return true;
}

void Broadcaster::ReadUdp() {
  if (udp_fd_ < 0) return;
  char buf[2048];
  for (;;) {
    const ssize_t n = recv(udp_fd_, buf, sizeof buf - 1, 0);
    if (n <= 0) break;
    std::string datagram(buf, static_cast<std::size_t>(n));
    std::size_t start = 0;
    while (start < datagram.size()) {
      std::size_t end = datagram.find('\n', start);
      if (end == std::string::npos) end = datagram.size();
      const std::string line = datagram.substr(start, end - start);
      start = end + 1;
      if (line.empty()) continue;
      for (const auto& m : decoder_.Feed(line, ++udp_lines_, NowNs(clock_)).messages) heard_.Apply(m);
    }
  }
}

void Broadcaster::Publish(const msgs::SimClock& clock) {
  msgs::ContactList list;
  list.source_id = source_id_;
  list.stamp_ns = clock.stamp_ns;
  list.step = clock.step;
  list.range_m = scenario_.ais.range_m;  // what the boats hear of it: a reader can draw a boat's picture
  const double t = static_cast<double>(clock.stamp_ns) * 1e-9;
  for (const auto& o : scenario_.obstacles) {
    msgs::Contact c;
    c.contact_id = o.id;
    c.source = msgs::ContactSource::kScripted;
    c.name = o.name.substr(0, msgs::kMaxNameLength);
    const Eigen::Vector2d p = o.PositionAt(t);
    const Eigen::Vector2d v = o.VelocityAt(t);
    c.x_m = p.x();
    c.y_m = p.y();
    c.course_rad = std::atan2(v.y(), v.x());
    c.speed_mps = v.norm();
    c.radius_m = o.radius_m;
    c.seen_ns = clock.stamp_ns;
    list.contacts.push_back(std::move(c));
  }
  for (const auto& [id, s] : fleet_) {
    msgs::Contact c;
    c.contact_id = id;
    c.source = msgs::ContactSource::kFleet;
    c.name = id;
    c.x_m = s.x_m;
    c.y_m = s.y_m;
    c.course_rad = std::atan2(s.vy_mps, s.vx_mps);
    c.speed_mps = std::hypot(s.vx_mps, s.vy_mps);
    c.radius_m = s.length_m / 2;
    c.seen_ns = s.stamp_ns;
    list.contacts.push_back(std::move(c));
  }
  AddAisContacts(logged_, clock, std::nullopt, list.contacts);
  if (heard_.size() > 0) {
    const std::uint64_t now = NowNs(clock_);
    heard_.Age(now);
    AddAisContacts(heard_, clock, now, list.contacts);
  }
  WriteBoatLists(list);
  std::vector<Eigen::Vector2d> fleet;
  for (const auto& [id, s] : fleet_) fleet.emplace_back(s.x_m, s.y_m);
  WritePages(std::move(list), *contacts_out_, fleet, reported_overflow_);
}

void Broadcaster::WriteBoatLists(const msgs::ContactList& all) {
  for (auto& b : boat_lists_) {
    msgs::ContactList mine;
    mine.source_id = all.source_id;
    mine.stamp_ns = all.stamp_ns;
    mine.step = all.step;
    mine.recipient_id = b.id;
    mine.range_m = scenario_.ais.range_m;
    // Where it was last heard of, or its start at time 0 (every run begins there).
    const auto known = fleet_.find(b.id);
    const Eigen::Vector2d at = known != fleet_.end() ? Eigen::Vector2d(known->second.x_m, known->second.y_m) : b.start;
    const std::uint64_t known_ns = known != fleet_.end() ? known->second.stamp_ns : 0;
    mine.contacts = ContactsWithin(all.contacts, at, WidenedRange(scenario_.ais.range_m, known_ns, all.stamp_ns));
    WritePages(std::move(mine), *b.out, {at}, b.reported_overflow);
  }
}

// A vessel heard at wall time h goes out as seen (now - h) before the step's stamp, so that
// the boats carry it on along its course for that long and count the doubt (contact_picture.hpp);
// without `now_ns` (logged traffic) as seen at the step.
void Broadcaster::AddAisContacts(const ais::ContactTable& table, const msgs::SimClock& clock,
                                 std::optional<std::uint64_t> now_ns, std::vector<msgs::Contact>& out) const {
  for (const auto& a : table.Snapshot()) {
    if (!a.position_m) continue;
    msgs::Contact c;
    c.contact_id = MmsiId(a.mmsi);
    c.source = msgs::ContactSource::kAis;
    c.name = a.name.substr(0, msgs::kMaxNameLength);
    c.x_m = a.position_m->x();
    c.y_m = a.position_m->y();
    c.course_rad = a.course_rad.value_or(0.0);
    c.speed_mps = a.speed_mps.value_or(0.0);
    c.radius_m = a.dimensions ? 0.5 * std::max(1.0, a.dimensions->length_m()) : 10.0;
    c.stale = a.stale;
    const std::uint64_t heard = a.last_position_ns.value_or(0);
    const std::uint64_t age = now_ns && *now_ns > heard ? *now_ns - heard : 0;
    c.seen_ns = clock.stamp_ns > age ? clock.stamp_ns - age : 0;
    out.push_back(std::move(c));
  }
}

void Broadcaster::WritePages(msgs::ContactList list, transport::Writer<msgs::ContactList>& out,
                             const std::vector<Eigen::Vector2d>& around, std::uint32_t& overflow_reported) {
  // More than one list carries: the pages go out in priority order (contact_priority.hpp), and
  // beyond max_pages_ the rest is counted and left out.
  std::uint32_t overflow = 0;
  if (list.contacts.size() > msgs::kMaxContacts) {
    const std::vector<std::size_t> order = PriorityOrder(list.contacts, around);
    const std::size_t carried = std::min(order.size(), max_pages_ * msgs::kMaxContacts);
    std::vector<msgs::Contact> kept;
    kept.reserve(carried);
    for (std::size_t i = 0; i < carried; ++i) kept.push_back(std::move(list.contacts[order[i]]));
    overflow = static_cast<std::uint32_t>(list.contacts.size() - carried);
    list.contacts = std::move(kept);
  }
  if (overflow != overflow_reported) {
    const std::string carried = std::to_string(max_pages_ * msgs::kMaxContacts);
    if (list.recipient_id.empty()) {
      service::Log(who_, overflow ? std::to_string(overflow) + " contacts beyond the " + carried +
                                        " the lists carry: each boat's farthest are left out (counted in each list)"
                                  : "every contact fits the lists again");
    } else {
      service::Log(who_, overflow ? std::to_string(overflow) + " contacts near " + list.recipient_id + " beyond the " +
                                        carried + " its list carries: the farthest are left out (counted in each page)"
                                  : "every contact near " + list.recipient_id + " fits its list again");
    }
    overflow_reported = overflow;
  }
  const std::size_t pages = std::max<std::size_t>(1, (list.contacts.size() + msgs::kMaxContacts - 1) / msgs::kMaxContacts);
  if (list.recipient_id.empty() && pages != reported_pages_) {
    service::Log(who_, std::to_string(list.contacts.size()) + " contacts in " + std::to_string(pages) + " page" +
                           (pages == 1 ? "" : "s") + " per step");
    reported_pages_ = pages;
  }
  for (std::size_t p = 0; p < pages; ++p) {
    msgs::ContactList page;
    page.source_id = list.source_id;
    page.stamp_ns = list.stamp_ns;
    page.step = list.step;
    page.page = static_cast<std::uint16_t>(p);
    page.pages = static_cast<std::uint16_t>(pages);
    page.overflow = overflow;
    page.recipient_id = list.recipient_id;
    page.range_m = list.range_m;
    const std::size_t from = p * msgs::kMaxContacts;
    const std::size_t to = std::min(list.contacts.size(), from + msgs::kMaxContacts);
    page.contacts.assign(std::make_move_iterator(list.contacts.begin() + static_cast<std::ptrdiff_t>(from)),
                         std::make_move_iterator(list.contacts.begin() + static_cast<std::ptrdiff_t>(to)));
    if (Result<bool> r = out.Write(page); !r) service::Log(who_, ToString(r.errors()));
  }
}

bool Broadcaster::Spin(std::chrono::nanoseconds max_wait) {
  bus_.Wait(max_wait);
  ReadUdp();
  for (auto& fleet : fleet_in_->Take()) {
    for (auto& s : fleet.states) {
      const std::string id = s.vehicle_id;  // before the move: `a[k] = move(v)` evaluates v first
      fleet_[id] = std::move(s);
    }
  }
  for (auto& r : run_in_->Take()) finished_ = finished_ || r.finished;
  for (auto& c : clock_in_->Take()) {
    if (c.finished) {
      finished_ = true;
      continue;
    }
    // Publish this step's list if not yet done, and the next step's at once: scripted obstacles
    // are known ahead, so physics finds the next list waiting instead of asking for it.
    for (std::uint64_t step = c.step; step <= c.step + 1; ++step) {
      if (last_step_ && step <= *last_step_) continue;
      msgs::SimClock at = c;
      at.step = step;
      at.stamp_ns = c.stamp_ns + (step - c.step) * c.period_ns;
      Publish(at);
      last_step_ = step;
    }
  }
  return !finished_;
}

}  // namespace vfleet::ais_broadcast
