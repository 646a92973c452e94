#pragma once
// "vfleet-ais decode": NMEA lines in, one gpsd-style JSON object per decoded message out.
// Rejected lines go to `err` with their line number and reason as they are met; a summary
// (counts by type and by cause) ends `err`. Returns the exit code: 0 (even if lines were
// rejected), 1 on a runtime failure such as an unwritable output, 2 if the input cannot be read.

#include <iosfwd>
#include <string>

#include "common/ais/reassembler.hpp"
#include "services/ais/gpsd_json.hpp"

namespace vfleet::ais_cli {

struct DecodeOptions {
  std::string input = "-";  // a file, or "-" for standard input
  GpsdJsonOptions json;
  ais::ReassemblyLimits reassembly;
  bool quiet = false;  // no per-line rejections, only the summary
};

int RunDecode(const DecodeOptions& options, std::ostream& out, std::ostream& err);

}  // namespace vfleet::ais_cli
