// CreateBus of a build without DDS (-DVFLEET_DDS=none): the core, the services' logic and their
// unit tests (on the in-process bus, memory_bus.hpp) build and run; processes that need a
// network bus refuse to start, saying why.
#include "common/transport/bus.hpp"
#include "common/transport/raw_bus.hpp"

namespace vfleet::transport {

std::string_view BackendName() { return "none"; }

std::string ProfileOptionHelp() { return "DDS profile (this build has no DDS: configure with -DVFLEET_DDS=fastdds or cyclonedds)"; }

namespace {
Error NoDds() {
  return Error{"transport", "this build has no DDS middleware (configured with -DVFLEET_DDS=none); "
                            "rebuild with -DVFLEET_DDS=fastdds or -DVFLEET_DDS=cyclonedds"};
}
}  // namespace

Result<std::unique_ptr<Bus>> CreateBus(const BusOptions& /*options*/) { return NoDds(); }
Result<std::string> CheckTransport(const BusOptions& /*options*/) { return NoDds(); }
Result<std::unique_ptr<RawBus>> CreateRawBus(const BusOptions& /*options*/) { return NoDds(); }

#define VFLEET_DEFINE_DECODE(Message)                                                                \
  template <>                                                                                        \
  Result<msgs::Message> DecodeCdr<msgs::Message>(const std::vector<std::uint8_t>& /*cdr*/) { return NoDds(); }
VFLEET_FOR_EACH_TOPIC_MESSAGE(VFLEET_DEFINE_DECODE)
#undef VFLEET_DEFINE_DECODE

}  // namespace vfleet::transport
