#pragma once
// What a boat knows of the vessels around it at one state: one view per vessel, whatever the
// number of sources that report it. The decisions about degraded contact inputs live here:
//  - the fleet's own boats come from the step's FleetState, exact, with the velocity each one's
//    controller steered for (its intent); a contact report of one of them (an AIS feed hears
//    the fleet too) is left out;
//  - the same vessel from two sources (a scripted obstacle and a feed, two feeds): the freshest
//    report wins;
//  - a report is carried on from its stamp to the state's along its course and speed, and
//    counts as age x uncertainty_mps closer than it is (the repulsion grows with the doubt);
//  - a report stamped after the state (a source's clock ahead) is taken as of the state;
//  - a report older than max_age_s is left out and counted: carried on that far it says
//    nothing about where the vessel is (the broadcaster flags its own stale targets earlier);
//  - with a contact range (range_m > 0, the scenario's ais.range_m), a report whose position is
//    farther than that from the boat's own in the fleet state is left out, before the freshest
//    of a vessel's reports is chosen: the boat then sees the same whatever its list held beyond
//    (common/msgs/contact_range.hpp).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "common/field/node.hpp"
#include "common/mission/controller.hpp"
#include "common/msgs/messages.hpp"

namespace vfleet::boat {

struct ContactPolicy {
  double uncertainty_mps = 1.0;  // a carried-on report's uncertainty grows this fast with its age
  double max_age_s = 120.0;      // older reports are left out
  double range_m = 0.0;          // > 0: reports farther from the boat are left out
};

struct ContactPicture {
  std::vector<mission::ContactView> views;  // for the mission's conditions
  std::vector<field::LiveContact> live;     // for the repel_contacts nodes, the same order
  std::size_t too_old = 0;                  // reports left out for their age
};

ContactPicture PictureContacts(const std::string& self_id, const msgs::FleetState& fleet,
                               const std::vector<const msgs::ContactList*>& lists, std::uint64_t state_stamp_ns,
                               const ContactPolicy& policy);

// What the boat's live nodes read (field::EvalContext) at its own state: the picture's contacts
// (a view: the picture must outlive it), the measured wind if any, the boat's own motion. The
// boat and the live view's field build it here, so the view shows what the boat computes.
field::EvalContext LiveContext(const ContactPicture& picture, const msgs::VehicleState& own,
                               const std::optional<msgs::Wind>& wind);

}  // namespace vfleet::boat
