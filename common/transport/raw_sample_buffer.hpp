#pragma once
// What both backends' raw readers keep between a middleware thread's delivery and the service's
// Take(): samples in arrival order, bounded (the oldest dropped and counted beyond the bound).

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <utility>
#include <vector>

#include "common/transport/raw_bus.hpp"

namespace vfleet::transport {

inline constexpr std::size_t kMaxUnreadRawSamples = 65536;

inline std::uint64_t WallClockNs() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

class RawSampleBuffer {
 public:
  void Push(RawSample sample) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (unread_.size() >= kMaxUnreadRawSamples) {
      unread_.erase(unread_.begin());
      ++dropped_;
    }
    unread_.push_back(std::move(sample));
  }
  std::vector<RawSample> Take() {
    std::vector<RawSample> out;
    std::lock_guard<std::mutex> lock(mutex_);
    out.swap(unread_);
    return out;
  }
  void CountDropped() { ++dropped_; }
  std::uint64_t dropped() const { return dropped_.load(); }
  void SetLost(std::uint64_t total) { lost_.store(total); }
  std::uint64_t lost() const { return lost_.load(); }

 private:
  std::mutex mutex_;
  std::vector<RawSample> unread_;
  std::atomic<std::uint64_t> dropped_{0};
  std::atomic<std::uint64_t> lost_{0};
};

}  // namespace vfleet::transport
