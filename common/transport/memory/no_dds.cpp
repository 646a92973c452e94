// CreateBus of a build without DDS (-DVFLEET_DDS=none): the core, the services' logic and their
// unit tests (on the in-process bus, memory_bus.hpp) build and run; processes that need a
// network bus refuse to start, saying why.
#include "common/transport/bus.hpp"

namespace vfleet::transport {

std::string_view BackendName() { return "none"; }

std::string ProfileOptionHelp() { return "DDS profile (this build has no DDS: configure with -DVFLEET_DDS=fastdds or cyclonedds)"; }

Result<std::unique_ptr<Bus>> CreateBus(const BusOptions& /*options*/) {
  return Error{"transport", "this build has no DDS middleware (configured with -DVFLEET_DDS=none); "
                            "rebuild with -DVFLEET_DDS=fastdds or -DVFLEET_DDS=cyclonedds"};
}

}  // namespace vfleet::transport
