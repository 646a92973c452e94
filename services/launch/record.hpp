#pragma once
// What a run leaves behind: every state, contact and event the launcher heard on the bus.

#include <map>
#include <string>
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

struct Record {
  std::vector<StateRow> states;
  std::vector<ContactRow> contacts;
  std::vector<msgs::Event> events;
  std::map<std::string, msgs::BoatStatus> status;  // the latest per boat
  double last_t_s = 0;
  bool finished = false;  // the physics clock said the run is over
};

}  // namespace vfleet::launch
