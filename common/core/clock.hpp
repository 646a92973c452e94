#pragma once
// The wall clock as services see it: how long they have waited for a step, how long a peer has
// been silent. Behind an interface so that a test can hold time still or move it on at will
// (ManualClock) and run a service's timeouts in microseconds, deterministically. Simulation time
// is something else: it comes on the wire (stamp_ns) from the physics stand-in.

#include <chrono>

namespace vfleet {

class Clock {
 public:
  using Duration = std::chrono::steady_clock::duration;
  using TimePoint = std::chrono::steady_clock::time_point;

  virtual ~Clock() = default;
  virtual TimePoint Now() const noexcept = 0;
};

// std::chrono::steady_clock: what every process runs on.
class SteadyClock final : public Clock {
 public:
  TimePoint Now() const noexcept override { return std::chrono::steady_clock::now(); }
};

// The one SteadyClock services default to.
inline Clock& SystemClock() {
  static SteadyClock clock;
  return clock;
}

// Time that moves only when told to. Not thread-safe: for single-threaded tests.
class ManualClock final : public Clock {
 public:
  TimePoint Now() const noexcept override { return now_; }
  void Advance(Duration by) noexcept { now_ += by; }

 private:
  TimePoint now_{};  // the epoch; only differences matter
};

}  // namespace vfleet
