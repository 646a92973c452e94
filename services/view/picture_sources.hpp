#pragma once
// Where vfleet-view's picture comes from: a fleet's DDS domain, live, or a recording (run.mcap)
// played again at a chosen speed. Each source runs on a thread of its own and updates the shared
// picture under its lock; the HTTP server reads it under the same lock.

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "common/core/result.hpp"
#include "common/transport/bus.hpp"
#include "services/view/fleet_picture.hpp"

namespace vfleet::view {

struct SharedPicture {
  std::mutex mutex;
  FleetPicture picture;
};

class PictureSource {
 public:
  virtual ~PictureSource() = default;
  // Ends the thread (and waits for it).
  virtual void Stop() = 0;
};

// Reads every topic the view draws from `bus` (a read-only participant, made by the caller)
// until stopped.
std::unique_ptr<PictureSource> StartLiveSource(std::unique_ptr<transport::Bus> bus, SharedPicture& shared);

// One recorded message, decoded later, as it plays.
struct RecordedSample {
  std::string topic;
  std::vector<std::uint8_t> cdr;
};

// Reads a recording whole (an error says what is wrong with it: a file cut short still plays up
// to its last complete chunk, with `note` saying so).
struct Recording {
  std::vector<RecordedSample> samples;  // in file order
  std::string note;
};
Result<Recording> ReadRecording(const std::string& path);

// Plays `recording` into the picture, simulated time paced at `speed` times real time (by the
// fleet states' stamps; 0: as fast as it decodes). A sample that does not decode is reported once
// per topic and skipped.
std::unique_ptr<PictureSource> StartReplaySource(Recording recording, double speed, SharedPicture& shared);

}  // namespace vfleet::view
