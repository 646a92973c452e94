#pragma once
// The one condition variable of a bus, for every backend: reader listeners raise it from the
// middleware's threads and Bus::Wait consumes it on the service's thread.

#include <chrono>
#include <condition_variable>
#include <mutex>

namespace vfleet::transport {

class DataNotifier {
 public:
  // Called from middleware threads: must not throw into them.
  void Notify() noexcept {
    try {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        pending_ = true;
      }
      changed_.notify_all();
    } catch (...) {
      // Locking can only fail on a broken mutex; the sample stays buffered and the next
      // Wait() timeout or notification picks it up.
    }
  }

  // True if data arrived since the previous call returned, waiting up to `timeout` for it.
  bool Wait(std::chrono::nanoseconds timeout) {
    // wait_for adds the timeout to now(): keep it far from overflowing (nanoseconds::max()).
    constexpr std::chrono::nanoseconds kLongest = std::chrono::hours(24 * 365);
    if (timeout > kLongest) timeout = kLongest;
    std::unique_lock<std::mutex> lock(mutex_);
    const bool woken = changed_.wait_for(lock, timeout, [this] { return pending_; });
    pending_ = false;
    return woken;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  bool pending_ = false;
};

}  // namespace vfleet::transport
