#pragma once
// The closing summary of a run: lines, messages by type, rejections by cause.

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>

#include "common/ais/decoder.hpp"

namespace vfleet::ais_cli {

// `output` says what went to stdout, e.g. "348 printed" or "244 contacts printed".
void PrintSummary(const std::string& command, const std::string& input_name,
                  const ais::DecoderStatistics& stats, const std::string& output, std::ostream& err);

// "line 12: checksum: mismatch: computed 4A, sentence says 4B"
void PrintRejections(const ais::Rejections& rejections, std::ostream& err);

// Nanoseconds of the process's monotonic clock.
std::uint64_t MonotonicNowNs();

}  // namespace vfleet::ais_cli
