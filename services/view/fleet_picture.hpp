#pragma once
// vfleet-view's picture of a fleet: the latest of everything a read-only participant hears
// (fleet states, statuses, contact lists, wind, missions, events, the run's state, the shore's
// heartbeat), fed from DDS live or from a recording, and told as the JSON of the view's API
// (docs/view.md). Pure logic and not thread-safe: the server serialises access.
//
// The field of a boat is evaluated here the way the boat evaluates it: its mission compiled by
// the same MissionController at the place its status reports (phase, bindings), with the contacts
// it would see (boat::PictureContacts) and the measured wind.

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/core/clock.hpp"
#include "common/core/result.hpp"
#include "common/msgs/messages.hpp"
#include "common/scenario/scenario.hpp"

namespace vfleet::view {

// What the field of one boat is computed from: copies, so that the sampling runs outside the
// picture's lock.
struct FieldInputs {
  std::string boat;
  msgs::VehicleState state;
  msgs::FleetState fleet;
  std::vector<msgs::ContactList> lists;
  mission::MissionSpec mission;
  msgs::BoatStatus status;
  std::optional<msgs::Wind> wind;
  double contact_range_m = 0;  // ais.range_m, as the lists or the scenario say: the boat hears no report beyond
};

// GET /api/field's answer: N x N samples over a square of side extent_m centred on the boat.
Result<nlohmann::json> SampleField(const FieldInputs& in, double extent_m, int grid);

class FleetPicture {
 public:
  // `source` is "live" or "replay"; the scenario (if known) gives the origin, the areas and the
  // extent to fit.
  FleetPicture(std::string source, std::optional<scenario::Scenario> scenario);

  void OnFleetState(const msgs::FleetState& fleet, Clock::TimePoint now);
  void OnStatus(const msgs::BoatStatus& status, Clock::TimePoint now);
  void OnContacts(const msgs::ContactList& list, Clock::TimePoint now);
  void OnWind(const msgs::Wind& wind);
  void OnMission(const msgs::Mission& mission);
  void OnEvent(const msgs::Event& event);
  void OnRunState(const msgs::SimClock& clock);
  void OnShoreHeartbeat(Clock::TimePoint now);

  // GET /api/scenario, /api/fleet, /api/events?since=, /api/mission?boat=, /api/field?boat=.
  nlohmann::json Scenario() const;
  nlohmann::json Fleet(Clock::TimePoint now) const;
  nlohmann::json Events(std::uint64_t since) const;
  Result<nlohmann::json> Mission(const std::string& boat) const;
  Result<nlohmann::json> Field(const std::string& boat, double extent_m, int grid) const;  // FieldInputsOf + SampleField
  Result<FieldInputs> FieldInputsOf(const std::string& boat) const;

  std::uint64_t events_total() const noexcept { return events_total_; }
  std::uint64_t fleet_updates() const noexcept { return fleet_updates_; }

  // The events kept for /api/events: older ones are dropped (events_total counts them all).
  static constexpr std::size_t kKeptEvents = 2000;
  static constexpr std::size_t kKeptRevisions = 8;  // per boat: the one it runs and those sent since
  // A broadcaster's last list this much simulated time older than the fleet's state: its
  // contacts are drawn stale (it has gone quiet).
  static constexpr double kQuietListS = 10.0;

 private:
  struct Heard {
    msgs::BoatStatus status;
    Clock::TimePoint at;
  };
  // A broadcaster's pages: those of its last step heard whole, and of the step coming in (drawn
  // until a step is whole, so that a step's first page does not hide the rest).
  struct Listed {
    std::uint64_t step = 0;
    std::uint64_t stamp_ns = 0;
    std::map<std::uint16_t, msgs::ContactList> filling;
    std::map<std::uint16_t, msgs::ContactList> whole;
  };

  std::vector<const msgs::ContactList*> LatestLists() const;
  const msgs::VehicleState* StateOf(const std::string& boat) const;
  // The mission the boat runs: the revision its status names, if heard (a revision it refused is
  // heard too, and is not the one it runs); with no status yet, the newest heard.
  const msgs::Mission* RunningMission(const std::string& boat) const;

  std::string source_;
  std::optional<scenario::Scenario> scenario_;
  std::optional<msgs::FleetState> fleet_;
  Clock::TimePoint fleet_at_{};
  std::map<std::string, Heard> statuses_;
  std::map<std::string, Listed> contacts_;  // by broadcasting source
  std::optional<Clock::TimePoint> contacts_at_;
  std::optional<msgs::Wind> wind_;
  std::map<std::string, std::map<std::uint32_t, msgs::Mission>> missions_;  // by boat, by revision
  std::deque<std::pair<std::uint64_t, msgs::Event>> events_;  // (sequence from 1, event)
  std::uint64_t events_total_ = 0;
  std::uint64_t fleet_updates_ = 0;
  bool finished_ = false;
  std::optional<Clock::TimePoint> shore_at_;
  // When this picture began (wall ms): event numbers start at 1 again in a new one.
  std::uint64_t epoch_ms_;
};

}  // namespace vfleet::view
