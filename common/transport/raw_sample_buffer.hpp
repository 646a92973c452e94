#pragma once
// What both backends' raw readers keep between a middleware thread's delivery and the service's
// Take() (unread_samples.hpp), and the samples the middleware reports lost.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <vector>

#include "common/transport/raw_bus.hpp"
#include "common/transport/unread_samples.hpp"

namespace vfleet::transport {

inline constexpr std::size_t kMaxUnreadRawSamples = 65536;

inline std::uint64_t WallClockNs() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

// The raw readers notify their bus at every delivery themselves (they have no SetWakes).
class RawSampleBuffer : public UnreadSamples<RawSample> {
 public:
  RawSampleBuffer() : UnreadSamples(kMaxUnreadRawSamples, kNeverWakes) {}
  std::vector<RawSample> Take() { return TakeAll(); }
  void SetLost(std::uint64_t total) { lost_.store(total); }
  std::uint64_t lost() const { return lost_.load(); }

 private:
  std::atomic<std::uint64_t> lost_{0};
};

}  // namespace vfleet::transport
