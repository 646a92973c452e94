#pragma once
// ContactList (and its Contacts): what the AIS service and scripted obstacles report.

#include "common/core/result.hpp"
#include "common/msgs/messages.hpp"
#include "vfleet_wire/vfleet.h"

namespace vfleet::transport::fastdds {

Result<wire::ContactList> ToWire(const msgs::ContactList& in);
Result<msgs::ContactList> FromWire(const wire::ContactList& in);

}  // namespace vfleet::transport::fastdds
