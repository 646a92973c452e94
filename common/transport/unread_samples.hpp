#pragma once
// What a DDS reader's listener has received and the service has not taken yet, in arrival order
// and bounded (the oldest dropped and counted beyond the bound), and whether a new sample wakes
// Bus::Wait (Reader::SetWakes): the buffering both DDS backends' readers and raw readers share.
// The listener pushes from the middleware's thread, the service takes and sets wakes from its own.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <utility>
#include <vector>

namespace vfleet::transport {

// Unread samples a reader keeps before dropping the oldest: a bound on memory if a service stops
// taking, far above what a 10 Hz loop accumulates between two takes.
inline constexpr std::size_t kMaxUnreadSamples = 4096;
inline constexpr std::size_t kNeverWakes = static_cast<std::size_t>(-1);

template <typename Sample>
class UnreadSamples {
 public:
  // Keeps at most `max_unread`; unread samples from `wake_batch` on wake Wait() even while
  // wakes are off.
  UnreadSamples(std::size_t max_unread, std::size_t wake_batch) : max_unread_(max_unread), wake_batch_(wake_batch) {}

  // Keeps the sample, dropping the oldest beyond the bound (counted in dropped()); true if it
  // should wake Wait().
  bool Push(Sample sample) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (unread_.size() >= max_unread_) {
      unread_.erase(unread_.begin());
      dropped_.fetch_add(1);
    }
    unread_.push_back(std::move(sample));
    return wakes_ || unread_.size() >= wake_batch_;
  }

  std::vector<Sample> TakeAll() {
    std::vector<Sample> out;
    std::lock_guard<std::mutex> lock(mutex_);
    out.swap(unread_);
    return out;
  }

  // Whether new samples wake Wait() from now on; true when wakes go on with samples waiting,
  // which should wake it at once. Under the same lock as Push, so no sample is missed.
  bool SetWakes(bool wakes) {
    std::lock_guard<std::mutex> lock(mutex_);
    wakes_ = wakes;
    return wakes && !unread_.empty();
  }

  // A sample lost before it could be kept (the middleware could not hand it over).
  void CountDropped() noexcept { dropped_.fetch_add(1); }
  std::uint64_t dropped() const noexcept { return dropped_.load(); }

 private:
  const std::size_t max_unread_;
  const std::size_t wake_batch_;
  std::mutex mutex_;
  std::vector<Sample> unread_;
  bool wakes_ = true;
  std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace vfleet::transport
