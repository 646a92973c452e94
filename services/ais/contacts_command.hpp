#pragma once
// "vfleet-ais contacts": decodes a feed into the contact table and prints the table at the end
// of input, one JSON object per contact in the local frame (x east, y north, metres; angles in
// degrees counter-clockwise from east, as in every vfleet file). Rejected lines are reported as
// by "decode". Exit codes as RunDecode.

#include <cstdint>
#include <iosfwd>
#include <string>

#include "common/ais/contacts.hpp"
#include "common/ais/reassembler.hpp"
#include "common/core/local_frame.hpp"

namespace vfleet::ais_cli {

struct ContactsOptions {
  std::string input = "-";
  GeoPoint origin;
  ais::ContactTableOptions table;
  ais::ReassemblyLimits reassembly;
  bool quiet = false;
};

int RunContacts(const ContactsOptions& options, std::ostream& out, std::ostream& err);

}  // namespace vfleet::ais_cli
