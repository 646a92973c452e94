#pragma once
// `vfleet-ais broadcast`: publishes one contact list per simulation step (in pages of at most
// 256 contacts, in priority order, contact_priority.hpp; beyond kMaxPages pages the rest is left
// out and counted in every page's `overflow`), following the physics
// clock (one step ahead: on step k's clock it publishes the lists of k and k + 1): the scenario's scripted obstacles at that step's time (constant velocity or waypoint
// paths), the fleet's own boats from their states (as AIS class B would report them), and real
// traffic decoded from NMEA files and a UDP port on 127.0.0.1. With a contact range (scenario
// ais.range_m) each boat also gets a list of its own, of the reports near it (contact_range.hpp),
// in its partition, written before the list of every contact that physics waits for.

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/ais/contacts.hpp"
#include "common/ais/decoder.hpp"
#include "common/core/clock.hpp"
#include "common/msgs/messages.hpp"
#include "common/scenario/scenario.hpp"
#include "common/transport/bus.hpp"

namespace vfleet::ais_broadcast {

class Broadcaster {
 public:
  // A step's list goes out in at most this many pages.
  static constexpr std::size_t kMaxPages = 16;

  // `clock` stamps the reports heard on the UDP port (a test may pass a ManualClock).
  Broadcaster(scenario::Scenario scenario, transport::Bus& bus, std::string source_id = "ais",
              Clock& clock = SystemClock());
  ~Broadcaster();

  // Loads the NMEA files and opens the UDP port; false (with the reason) on failure.
  bool Open(std::string& error);
  // One pass: takes clock ticks and states, publishes the lists due. False once finished.
  bool Spin(std::chrono::nanoseconds max_wait);
  const std::string& who() const noexcept { return who_; }
  // What it wrote (the contact lists), for service::AwaitLastAcknowledgments before the process ends.
  std::vector<transport::WriterBase*> writers() const;
  // Fewer pages per step than kMaxPages (a test of the overflow, a link that carries less).
  void LimitPages(std::size_t pages) noexcept { max_pages_ = std::max<std::size_t>(1, std::min(pages, kMaxPages)); }
  std::size_t real_contacts() const noexcept { return logged_.size() + heard_.size(); }

 private:
  void ReadUdp();
  void Publish(const msgs::SimClock& clock);
  // One boat's own list, if the scenario gives the contacts a range.
  struct BoatLists {
    std::string id;
    Eigen::Vector2d start;  // where the boat was at time 0, until a fleet state says more
    std::unique_ptr<transport::Writer<msgs::ContactList>> out;
    std::uint32_t reported_overflow = 0;
  };

  void WriteBoatLists(const msgs::ContactList& all);
  // Writes `list` in pages to `out`; past the pages, keeps the contacts nearest the boats at
  // `around` (contact_priority.hpp). `overflow_reported`: the overflow last logged for this list.
  void WritePages(msgs::ContactList list, transport::Writer<msgs::ContactList>& out,
                  const std::vector<Eigen::Vector2d>& around, std::uint32_t& overflow_reported);
  void AddAisContacts(const ais::ContactTable& table, const msgs::SimClock& clock, std::optional<std::uint64_t> now_ns,
                      std::vector<msgs::Contact>& out) const;

  scenario::Scenario scenario_;
  transport::Bus& bus_;
  Clock& clock_;
  std::string source_id_;
  std::string who_ = "vfleet-ais";
  std::unique_ptr<transport::Reader<msgs::SimClock>> clock_in_;
  std::unique_ptr<transport::Reader<msgs::SimClock>> run_in_;
  std::unique_ptr<transport::Reader<msgs::FleetState>> fleet_in_;
  std::unique_ptr<transport::Writer<msgs::ContactList>> contacts_out_;
  std::vector<BoatLists> boat_lists_;
  std::map<std::string, msgs::VehicleState> fleet_;
  std::size_t max_pages_ = kMaxPages;
  std::size_t reported_pages_ = 1;  // pages per step, as last logged
  ais::Decoder decoder_;
  // Logged traffic (files) is a snapshot, as if all of it had just been heard; traffic heard on
  // the UDP port is aged on the wall clock: reported with its age, stale and then forgotten.
  ais::ContactTable logged_;
  ais::ContactTable heard_;
  int udp_fd_ = -1;
  std::size_t udp_lines_ = 0;
  std::optional<std::uint64_t> last_step_;
  bool finished_ = false;
  std::uint32_t reported_overflow_ = 0;
};

}  // namespace vfleet::ais_broadcast
