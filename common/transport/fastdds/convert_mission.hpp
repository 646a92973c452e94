#pragma once
// Mission: phases of field trees with their transitions and bindings (shore -> boat).

#include "common/core/result.hpp"
#include "common/msgs/messages.hpp"
#include "vfleet_wire/vfleet.h"

namespace vfleet::transport::fastdds {

Result<wire::Mission> ToWire(const msgs::Mission& in);
Result<msgs::Mission> FromWire(const wire::Mission& in);

}  // namespace vfleet::transport::fastdds
