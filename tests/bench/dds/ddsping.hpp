#pragma once
// vfleet-bench-ddsping: the raw round-trip baseline for the control loop, one per DDS vendor.
//
// The ping process writes a VehicleState (the generated wire type, the vendor's API directly: no
// bus, no conversion) and waits, on a condition variable its reader's listener signals, for the
// ActuatorCommand answering that step; the pong process (this program started again with
// --pong) answers each state. Same topics, QoS (common/transport/topics.hpp through the
// backend's writer and reader QoS) and loopback profile (loaded and verified the way the bus
// does) as the real system, so the boat's measured loop latency can be set against it.
//
// The pong answers from its listener by default (one thread hand-off per round trip, in the
// ping); --pong-thread makes it hand each state to its main thread first, as a service on the
// bus does (two hand-offs). ddsping_main.cpp holds the measurement; fastdds_ping.cpp and
// cyclonedds_ping.cpp the vendor's endpoints.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

namespace vfleet::bench {

struct PingOptions {
  int rounds = 20000;
  int warmup = 1000;
  int domain = -1;  // -1: derived from the pid, away from the tests' and services' ids
  std::string profile;
  bool pong = false;
  bool pong_thread = false;
};

// One participant with one writer and one reader: states out and commands in for the ping, the
// other way round for the pong.
class PingEndpoints {
 public:
  virtual ~PingEndpoints() = default;
  virtual bool Matched() const = 0;
  virtual std::string Description() const = 0;  // the verified transport
  // The ping.
  virtual bool WriteState(std::uint64_t step, std::uint64_t stamp_ns) = 0;
  virtual bool WaitForCommand(std::uint64_t min_step, std::chrono::milliseconds timeout) = 0;
  // The pong: answer each state from the listener, or (false) keep it for AnswerNextState.
  virtual void AnswerInListener(bool on) = 0;
  virtual bool AnswerNextState(std::chrono::milliseconds timeout) = 0;
};

// Throws std::invalid_argument when the profile is refused, std::runtime_error when the
// middleware fails.
std::unique_ptr<PingEndpoints> MakePingEndpoints(const PingOptions& options, bool ping);
extern const char* const kPingVendor;      // "Fast DDS", "Cyclone DDS"
extern const char* const kPingProfileHelp;  // what --profile takes by default

// The latest sample of one type, handed from a listener to a waiting thread.
template <typename Sample>
class Mailbox {
 public:
  void Put(const Sample& sample) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      latest_ = sample;
    }
    changed_.notify_one();
  }
  // Waits for a sample accepted by `wanted`, up to `timeout`.
  template <typename Wanted>
  std::optional<Sample> WaitFor(Wanted wanted, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!changed_.wait_for(lock, timeout, [&] { return latest_ && wanted(*latest_); })) return std::nullopt;
    std::optional<Sample> out = std::move(latest_);
    latest_.reset();
    return out;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<Sample> latest_;
};

}  // namespace vfleet::bench
