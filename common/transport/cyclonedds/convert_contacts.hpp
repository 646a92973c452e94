#pragma once
// ContactList (and its Contacts): what the AIS service and scripted obstacles report.

#include "common/core/error.hpp"
#include "common/core/result.hpp"
#include "common/msgs/messages.hpp"
#include "common/transport/cyclonedds/wire_arena.hpp"
#include "vfleet_wire_c/vfleet.h"

namespace vfleet::transport::cyclonedds {

// ToWire fills `out` (pointing into `arena`) and returns every problem; empty: ready to write.
Errors ToWire(const msgs::ContactList& in, vfleet_wire_ContactList& out, WireArena& arena);
Result<msgs::ContactList> FromWire(const vfleet_wire_ContactList& in);

}  // namespace vfleet::transport::cyclonedds
