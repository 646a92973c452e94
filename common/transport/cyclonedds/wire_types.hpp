#pragma once
// Which idlc-generated C type and topic descriptor carry each plain message.

#include <dds/dds.h>

#include "common/msgs/messages.hpp"
#include "common/transport/bus.hpp"
#include "common/transport/cyclonedds/convert_contacts.hpp"
#include "common/transport/cyclonedds/convert_environment.hpp"
#include "common/transport/cyclonedds/convert_fleet.hpp"
#include "common/transport/cyclonedds/convert_mission.hpp"
#include "common/transport/cyclonedds/convert_vehicle.hpp"
#include "vfleet_wire_c/vfleet.h"

namespace vfleet::transport::cyclonedds {

template <typename T>
struct WireOf;

#define VFLEET_WIRE_TYPE(Message)                                                                \
  template <>                                                                                    \
  struct WireOf<msgs::Message> {                                                                 \
    using Type = vfleet_wire_##Message;                                                          \
    static const dds_topic_descriptor_t& Descriptor() { return vfleet_wire_##Message##_desc; } \
  };

VFLEET_FOR_EACH_TOPIC_MESSAGE(VFLEET_WIRE_TYPE)

#undef VFLEET_WIRE_TYPE

}  // namespace vfleet::transport::cyclonedds
