#include "common/ais/message.hpp"

namespace vfleet::ais {
namespace {

// Wraps a decoder's Result<T> into a Result<Message>.
template <typename T>
Result<Message> As(Result<T> decoded) {
  if (!decoded) return decoded.errors();
  return Message(std::move(decoded).value());
}

}  // namespace

Result<Message> DecodeMessage(const Bits& bits) {
  if (bits.size() < kHeaderBits) {
    return Error{"message", std::to_string(bits.size()) + " bits, too short for a header (" +
                                std::to_string(kHeaderBits) + ")"};
  }
  const MessageHeader header = ReadHeader(bits);
  switch (header.type) {
    case 1:
    case 2:
    case 3: return As(DecodeClassAPosition(bits));
    case 5: return As(DecodeStaticVoyage(bits));
    case 18: return As(DecodeClassBPosition(bits));
    case 19: return As(DecodeClassBExtended(bits));
    case 21: return As(DecodeAidToNavigation(bits));
    case 24:
      switch (ClassBStaticPart(bits)) {
        case 0: return As(DecodeClassBStaticA(bits));
        case 1: return As(DecodeClassBStaticB(bits));
        default:
          return Error{MessageWhere(24), "part number " + std::to_string(ClassBStaticPart(bits)) +
                                             " is not defined (0 = A, 1 = B)"};
      }
    case 27: return As(DecodeLongRange(bits));
    default: break;
  }
  if (header.type == 0 || header.type > 27) {
    return Error{"message", "type " + std::to_string(header.type) + " is not defined by ITU-R M.1371"};
  }
  return Message(UnsupportedMessage{header, bits.size()});
}

const MessageHeader& HeaderOf(const Message& message) noexcept {
  return std::visit([](const auto& m) -> const MessageHeader& { return m.header; }, message);
}

bool IsSupported(const Message& message) noexcept {
  return !std::holds_alternative<UnsupportedMessage>(message);
}

std::string TypeLabel(const Message& message) {
  std::string label = std::to_string(HeaderOf(message).type);
  if (std::holds_alternative<ClassBStaticA>(message)) label += 'A';
  if (std::holds_alternative<ClassBStaticB>(message)) label += 'B';
  return label;
}

}  // namespace vfleet::ais
