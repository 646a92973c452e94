#pragma once
// A decoded AIS message: one of the types this library understands, or UnsupportedMessage for a
// well-formed message of another type (4, 6, 8, ...), which callers count and skip.

#include <cstddef>
#include <string>
#include <variant>

#include "common/ais/messages/aid_to_navigation.hpp"
#include "common/ais/messages/class_a_position.hpp"
#include "common/ais/messages/class_b_position.hpp"
#include "common/ais/messages/class_b_static.hpp"
#include "common/ais/messages/long_range.hpp"
#include "common/ais/messages/static_voyage.hpp"
#include "common/ais/sixbit.hpp"
#include "common/core/result.hpp"

namespace vfleet::ais {

struct UnsupportedMessage {
  MessageHeader header;
  std::size_t bit_count = 0;
};

using Message = std::variant<ClassAPositionReport, StaticVoyageData, ClassBPositionReport,
                             ClassBExtendedReport, AidToNavigationReport, ClassBStaticA,
                             ClassBStaticB, LongRangeReport, UnsupportedMessage>;

// Errors: "message" when even the header is missing or the type is not one ITU-R M.1371 defines
// (0, 28-63), "message type N" when a message of a known type is malformed.
Result<Message> DecodeMessage(const Bits& bits);

const MessageHeader& HeaderOf(const Message& message) noexcept;
bool IsSupported(const Message& message) noexcept;

// "1", "5", "24A", "24B", ...: the type as reports and summaries name it.
std::string TypeLabel(const Message& message);

}  // namespace vfleet::ais
