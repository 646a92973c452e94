#pragma once
// One message as CSV rows (vfleet-record export): the columns a plot or a spreadsheet needs,
// angles in degrees, times in seconds. Lists give one row per element (a fleet state one per
// boat, a contact list one per contact) with the sample's own columns repeated.

#include <ostream>
#include <string>

#include "common/msgs/messages.hpp"

namespace vfleet::record {

template <typename T>
struct Csv;

#define VFLEET_DECLARE_CSV(Message)                          \
  template <>                                                \
  struct Csv<msgs::Message> {                                \
    static const char* Header();                             \
    static void Rows(const msgs::Message& m, std::ostream& out); \
  };
VFLEET_DECLARE_CSV(VehicleState)
VFLEET_DECLARE_CSV(FleetState)
VFLEET_DECLARE_CSV(ActuatorCommand)
VFLEET_DECLARE_CSV(SimClock)
VFLEET_DECLARE_CSV(Wind)
VFLEET_DECLARE_CSV(ContactList)
VFLEET_DECLARE_CSV(Mission)
VFLEET_DECLARE_CSV(BoatStatus)
VFLEET_DECLARE_CSV(FleetCommand)
VFLEET_DECLARE_CSV(Heartbeat)
VFLEET_DECLARE_CSV(Event)
#undef VFLEET_DECLARE_CSV

}  // namespace vfleet::record
