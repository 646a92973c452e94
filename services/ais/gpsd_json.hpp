#pragma once
// Decoded messages as the JSON objects gpsd prints ("gpsdecode -j", scaled): gpsd's field names,
// order, units and rounding, and gpsd's way of showing "not available" (heading 511, course
// 360.0, lat 91.0, speed "nan", turn "nan"), so that the two outputs can be compared field by
// field. The "device" field is left out.
//
// gpsd 3.22 quirks reproduced on purpose (each is documented where it is written):
//  - "turn" is the magnitude of the rate of turn, without its sign (unless signed_turn is set);
//  - type 27 prints lat/lon rounded to 0.1 degree and "status" as text;
//  - type 24 "vendorid" is the 7-character pre-M.1371-4 vendor field, printed next to the
//    model and serial that newer editions carve out of the same bits;
//  - type 24 parts A and B are held and merged (see Type24Mode), and only when both halves were
//    heard on the same radio channel ('A', '1' or none; 'B' or '2'), as gpsd keeps one pairing
//    queue per channel. The contact table pairs them by MMSI alone.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/ais/decoder.hpp"

namespace vfleet::ais_cli {

using Json = nlohmann::ordered_json;

enum class Type24Mode {
  kMerged,  // as "gpsdecode -j": only a part B whose part A was seen, printed as one object
  kSplit,   // as "gpsdecode -j --split24": part A as seen, B merged if its A was seen, else alone
};

struct GpsdJsonOptions {
  Type24Mode type24 = Type24Mode::kMerged;
  bool signed_turn = false;  // print the rate of turn with its sign (gpsd drops it)
  bool origin = false;       // add an "origin" object: lines, talker, channel, source, time
};

class GpsdJsonWriter {
 public:
  explicit GpsdJsonWriter(GpsdJsonOptions options = {}) : options_(options) {}

  // The object to print for this message, or nothing (a type 24 half held back).
  std::optional<Json> Convert(const ais::DecodedMessage& message);

 private:
  using PendingA = std::vector<ais::ClassBStaticA>;
  std::optional<Json> PartA(const ais::ClassBStaticA& a, PendingA& pending);
  std::optional<Json> PartB(const ais::ClassBStaticB& b, PendingA& pending);

  GpsdJsonOptions options_;
  // Part A names waiting for their part B, per channel, like gpsd's small rings of 8 (newest
  // last; a newer A of the same MMSI replaces the older one).
  static constexpr std::size_t kPendingPartA = 8;
  PendingA pending_a_channel_a_;
  PendingA pending_a_channel_b_;
};

// One line of output. Invalid UTF-8 cannot come from the decoder (it accepts printable ASCII
// only), but is replaced rather than thrown on, should it ever.
std::string DumpLine(const Json& json);

// gpsd prints fixed decimals ("%.6f"); the double nearest to that text, so that the JSON value
// equals gpsd's whatever the serializer's own formatting.
double Rounded(double value, int decimals);

}  // namespace vfleet::ais_cli
