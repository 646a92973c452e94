// libFuzzer target: an arbitrary chunk of an AIS feed through the whole pipeline (sentence
// parsing, reassembly, de-armouring, message decoding, gpsd JSON, contacts). Besides the
// sanitizers' checks it traps if a line is reported twice or a decoded value breaks the
// "unknown is std::nullopt, never a sentinel number" rule.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string_view>
#include <type_traits>

#include "common/ais/contacts.hpp"
#include "common/ais/decoder.hpp"
#include "services/ais/gpsd_json.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

using namespace vfleet;
using namespace vfleet::ais;

using fuzz::Require;

void CheckPosition(const std::optional<GeoPoint>& p) {
  if (!p) return;
  Require(std::isfinite(p->lat_deg) && std::isfinite(p->lon_deg));
  Require(std::fabs(p->lat_deg) <= 90.0 && std::fabs(p->lon_deg) <= 180.0);
}

void CheckAngle(const std::optional<double>& compass_deg) {
  if (compass_deg) Require(*compass_deg >= 0.0 && *compass_deg < 360.0);
}

void CheckMessage(const Message& message) {
  std::visit(
      [](const auto& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, ClassAPositionReport>) {
          CheckPosition(m.position);
          CheckAngle(m.course_compass_deg);
          CheckAngle(m.heading_compass_deg);
          if (m.speed_knots) Require(*m.speed_knots <= 102.2);
          if (m.utc_second) Require(*m.utc_second < 60);
        } else if constexpr (std::is_same_v<T, ClassBPositionReport> || std::is_same_v<T, ClassBExtendedReport>) {
          CheckPosition(m.kinematics.position);
          CheckAngle(m.kinematics.course_compass_deg);
          CheckAngle(m.kinematics.heading_compass_deg);
        } else if constexpr (std::is_same_v<T, LongRangeReport>) {
          CheckPosition(m.position);
          CheckAngle(m.course_compass_deg);
        } else if constexpr (std::is_same_v<T, AidToNavigationReport>) {
          CheckPosition(m.position);
          Require(m.name.size() <= 34);
        }
      },
      message);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Small limits, so that expiry and eviction run on short inputs too.
  ReassemblyLimits limits;
  limits.max_pending = 3;
  limits.max_sentences_between = 4;
  limits.timeout_ns = 5'000'000'000;
  Decoder decoder(limits);
  ais_cli::GpsdJsonOptions json_options;
  json_options.type24 = size % 2 ? ais_cli::Type24Mode::kSplit : ais_cli::Type24Mode::kMerged;
  json_options.origin = true;
  ais_cli::GpsdJsonWriter writer(json_options);
  ContactTable contacts(LocalFrame({43.0, 5.0}));
  std::map<std::size_t, int> uses;

  const auto take = [&](const FeedResult& r) {
    for (const auto& m : r.messages) {
      CheckMessage(m.message);
      for (auto l : m.provenance.lines) ++uses[l];
      if (auto j = writer.Convert(m)) (void)ais_cli::DumpLine(*j);
      contacts.Apply(m);
    }
    for (const auto& s : r.skipped) for (auto l : s.lines) ++uses[l];
    for (const auto& x : r.rejections) ++uses[x.line];
  };

  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::size_t start = 0, number = 0;
  while (start <= input.size()) {
    const auto end = input.find('\n', start);
    const std::string_view line = input.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start);
    ++number;
    // Time runs at a second per line, so the timeout matters as well as the sentence window.
    take(decoder.Feed(line, number, number * 1'000'000'000ULL));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  take(decoder.Finish());
  contacts.Age(number * 1'000'000'000ULL + 1);
  for (const auto& c : contacts.Snapshot()) {
    if (c.position_m) Require(std::isfinite(c.position_m->x()) && std::isfinite(c.position_m->y()));
  }

  for (const auto& [line, count] : uses) Require(count == 1 && line >= 1 && line <= number);
  Require(uses.size() + decoder.statistics().ignored_lines == number);
  return 0;
}
