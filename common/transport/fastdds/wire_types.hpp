#pragma once
// Which generated wire type and Fast DDS type support carry each plain message.

#include "common/msgs/messages.hpp"
#include "common/transport/bus.hpp"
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
  };

VFLEET_FOR_EACH_TOPIC_MESSAGE(VFLEET_WIRE_TYPE)

#undef VFLEET_WIRE_TYPE

}  // namespace vfleet::transport::fastdds
