#pragma once
// Which generated wire type and Fast DDS type support carry each plain message.

#include "common/msgs/messages.hpp"
#include "common/transport/fastdds/convert_contacts.hpp"
#include "common/transport/fastdds/convert_environment.hpp"
#include "common/transport/fastdds/convert_fleet.hpp"
#include "common/transport/fastdds/convert_mission.hpp"
#include "common/transport/fastdds/convert_vehicle.hpp"
#include "vfleet_wire/vfleetPubSubTypes.h"

namespace vfleet::transport::fastdds {

template <typename T>
struct WireOf;

#define VFLEET_WIRE_TYPE(Message)                 \
  template <>                                     \
  struct WireOf<msgs::Message> {                  \
    using Type = wire::Message;                   \
    using PubSubType = wire::Message##PubSubType; \
  }

VFLEET_WIRE_TYPE(VehicleState);
VFLEET_WIRE_TYPE(FleetState);
VFLEET_WIRE_TYPE(ActuatorCommand);
VFLEET_WIRE_TYPE(Wind);
VFLEET_WIRE_TYPE(SimClock);
VFLEET_WIRE_TYPE(ContactList);
VFLEET_WIRE_TYPE(Mission);
VFLEET_WIRE_TYPE(BoatStatus);
VFLEET_WIRE_TYPE(FleetCommand);
VFLEET_WIRE_TYPE(Event);

#undef VFLEET_WIRE_TYPE

}  // namespace vfleet::transport::fastdds
