#pragma once
// "I am here" once a second of the clock, on a heartbeat topic with a liveliness lease
// (common/transport/topics.hpp): a failsafe on the other side hears the beats stop, and the
// middleware reports the writer gone when the process dies.

#include <memory>
#include <optional>
#include <string>

#include "common/core/clock.hpp"
#include "common/transport/bus.hpp"

namespace vfleet::service {

class HeartbeatSender {
 public:
  HeartbeatSender(transport::Bus& bus, const transport::Topic<msgs::Heartbeat>& topic, std::string source, Clock& clock)
      : out_(transport::MakeWriter(bus, topic)), source_(std::move(source)), clock_(clock) {}

  // Sends a beat if a second has passed since the last one (the first at once).
  void Beat() {
    const Clock::TimePoint now = clock_.Now();
    if (last_ && now - *last_ < std::chrono::seconds(1)) return;
    last_ = now;
    msgs::Heartbeat h;
    h.source = source_;
    h.sequence = ++beats_;
    h.wall_ns = static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(now.time_since_epoch()).count());
    (void)out_->Write(h);
  }

 private:
  std::unique_ptr<transport::Writer<msgs::Heartbeat>> out_;
  std::string source_;
  Clock& clock_;
  std::uint64_t beats_ = 0;
  std::optional<Clock::TimePoint> last_;
};

}  // namespace vfleet::service
