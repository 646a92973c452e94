#pragma once
// The one condition variable of a bus, for every backend: reader listeners raise it from the
// middleware's threads and Bus::Wait consumes it on the service's thread. It counts the samples
// raised since the last Wait() returned, so that a service that knows how many answers it awaits
// is woken once, by the last, instead of once per answer (each wake-up is a context switch).

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <condition_variable>
#include <mutex>

namespace vfleet::transport {

class DataNotifier {
 public:
  // Called from middleware threads: must not throw into them.
  void Notify(std::size_t samples = 1) noexcept {
    try {
      bool wake = false;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        pending_ += samples;
        wake = pending_ >= wanted_;
      }
      if (wake) changed_.notify_all();
    } catch (...) {
      // Locking can only fail on a broken mutex; the sample stays buffered and the next
      // Wait() timeout or notification picks it up.
    }
  }

  // True once `samples` (at least 1) arrived since the previous call returned, waiting up to
  // `timeout` for them. Fewer than that by the timeout: false (what came is still buffered).
  bool Wait(std::chrono::nanoseconds timeout, std::size_t samples = 1) {
    // wait_for adds the timeout to now(): keep it far from overflowing (nanoseconds::max()).
    constexpr std::chrono::nanoseconds kLongest = std::chrono::hours(24 * 365);
    if (timeout > kLongest) timeout = kLongest;
    std::unique_lock<std::mutex> lock(mutex_);
    wanted_ = std::max<std::size_t>(1, samples);
    const bool woken = changed_.wait_for(lock, timeout, [this] { return pending_ >= wanted_; });
    pending_ = 0;
    wanted_ = 1;
    return woken;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::size_t pending_ = 0;  // samples raised since the last Wait() returned
  std::size_t wanted_ = 1;   // how many the current Wait() is for
};

}  // namespace vfleet::transport
