#pragma once
// What a run leaves behind: every state, contact, status and event the launcher heard on the bus.

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/msgs/messages.hpp"

namespace vfleet::launch {

struct StateRow {
  double t_s;
  std::uint64_t step;
  std::string vehicle;
  double x_m, y_m, heading_rad, speed_mps;
};

struct ContactRow {
  double t_s;
  std::uint64_t step;
  std::string id;
  msgs::ContactSource source;
  double x_m, y_m, course_rad, speed_mps, radius_m;
};

// A boat's status as it published it (on a change, and every second of its time).
struct StatusRow {
  double t_s;
  std::string vehicle;
  msgs::BoatMode mode;
  std::string phase;
  std::uint32_t revision;
  std::string failsafe;
  std::string nearest_contact;
  double nearest_contact_m;
  std::string dead_end;  // "" none
};

struct Record {
  std::vector<StateRow> states;
  std::vector<ContactRow> contacts;
  std::vector<StatusRow> statuses;
  std::vector<msgs::Event> events;
  std::map<std::string, msgs::BoatStatus> status;  // the latest per boat
  double last_t_s = 0;
  std::optional<std::uint64_t> last_state_step;
  // Steps whose fleet state the launcher never heard (before the first it heard too: a run
  // starts at step 0), as ranges [first, last].
  std::vector<std::pair<std::uint64_t, std::uint64_t>> missed_state_steps;
  bool finished = false;  // the physics clock said the run is over
  std::uint64_t finished_step = 0;  // the step the finished clock names: the last state is of the one before
};

}  // namespace vfleet::launch
