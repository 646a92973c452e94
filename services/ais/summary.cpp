#include "services/ais/summary.hpp"

#include <chrono>
#include <ostream>

namespace vfleet::ais_cli {
namespace {

template <typename Map>
void PrintCounts(const char* title, const Map& counts, std::ostream& err) {
  if (counts.empty()) return;
  err << "  " << title << ':';
  bool first = true;
  for (const auto& [key, count] : counts) {
    err << (first ? " " : ", ") << key << ": " << count;
    first = false;
  }
  err << '\n';
}

}  // namespace

void PrintRejections(const ais::Rejections& rejections, std::ostream& err) {
  for (const auto& r : rejections) err << "line " << r.line << ": " << r.error.ToString() << '\n';
}

void PrintSummary(const std::string& command, const std::string& input_name,
                  const ais::DecoderStatistics& s, const std::string& output, std::ostream& err) {
  err << "vfleet-ais " << command << ": " << input_name << ": " << s.lines << " lines, " << s.messages
      << " messages decoded (" << output << "), " << s.skipped
      << " of types not decoded here, " << s.rejected_lines << " lines rejected, " << s.ignored_lines
      << " blank or comment\n";
  PrintCounts("decoded by type", s.decoded_by_type, err);
  PrintCounts("skipped by type", s.skipped_by_type, err);
  PrintCounts("rejected lines by cause", s.rejected_by_cause, err);
}

std::uint64_t MonotonicNowNs() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::steady_clock::now().time_since_epoch())
                                        .count());
}

}  // namespace vfleet::ais_cli
