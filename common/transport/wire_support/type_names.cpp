// The IDL's type names (idl/vfleet.idl: module vfleet::wire), which both generators keep.
#include "common/transport/raw_bus.hpp"

namespace vfleet::transport {

#define VFLEET_DEFINE_TYPE_NAME(Message) \
  template <>                            \
  const char* WireTypeName<msgs::Message>() { return "vfleet::wire::" #Message; }
VFLEET_FOR_EACH_TOPIC_MESSAGE(VFLEET_DEFINE_TYPE_NAME)
#undef VFLEET_DEFINE_TYPE_NAME

}  // namespace vfleet::transport
