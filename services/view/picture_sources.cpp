#include "services/view/picture_sources.hpp"

#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <type_traits>

#include "common/record/mcap_reader.hpp"
#include "common/transport/raw_bus.hpp"
#include "common/transport/topics.hpp"
#include "services/common/service_support.hpp"

namespace vfleet::view {
namespace {

using Now = Clock::TimePoint;

// What the picture does with one message of each topic it draws.
void Apply(FleetPicture& p, const msgs::FleetState& m, Now now) { p.OnFleetState(m, now); }
void Apply(FleetPicture& p, const msgs::BoatStatus& m, Now now) { p.OnStatus(m, now); }
void Apply(FleetPicture& p, const msgs::ContactList& m, Now now) { p.OnContacts(m, now); }
void Apply(FleetPicture& p, const msgs::Wind& m, Now) { p.OnWind(m); }
void Apply(FleetPicture& p, const msgs::Mission& m, Now) { p.OnMission(m); }
void Apply(FleetPicture& p, const msgs::Event& m, Now) { p.OnEvent(m); }
void Apply(FleetPicture& p, const msgs::SimClock& m, Now) { p.OnRunState(m); }
void Apply(FleetPicture& p, const msgs::Heartbeat&, Now now) { p.OnShoreHeartbeat(now); }

// Calls f(topic) for each topic the view reads.
template <typename F>
void ForEachDrawnTopic(F f) {
  f(transport::kFleetStateTopic);
  f(transport::InPartition(transport::kBoatStatusTopic, transport::kAnyPartition));  // every boat's partition
  f(transport::kContactListTopic);
  f(transport::kWindTopic);
  f(transport::kMissionTopic);
  f(transport::InPartition(transport::kEventTopic, transport::kAnyPartition));  // every writer's
  f(transport::kRunStateTopic);
  f(transport::kShoreHeartbeatTopic);
}

class LiveSource final : public PictureSource {
 public:
  LiveSource(std::unique_ptr<transport::Bus> bus, SharedPicture& shared) : bus_(std::move(bus)), shared_(shared) {
    ForEachDrawnTopic([this](const auto& topic) {
      std::shared_ptr reader = transport::MakeReader(*bus_, topic);
      pumps_.push_back([reader](FleetPicture& p, Now now) {
        for (auto& m : reader->Take()) Apply(p, m, now);
      });
    });
    thread_ = std::thread([this] { Run(); });
  }
  ~LiveSource() override { Stop(); }
  void Stop() override {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

 private:
  void Run() {
    while (!stop_) {
      bus_->Wait(std::chrono::milliseconds(50));
      std::lock_guard<std::mutex> lock(shared_.mutex);
      const Now now = SystemClock().Now();
      for (auto& pump : pumps_) pump(shared_.picture, now);
    }
  }

  std::unique_ptr<transport::Bus> bus_;
  SharedPicture& shared_;
  std::vector<std::function<void(FleetPicture&, Now)>> pumps_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

class ReplaySource final : public PictureSource {
 public:
  ReplaySource(Recording recording, double speed, SharedPicture& shared)
      : recording_(std::move(recording)), speed_(speed), shared_(shared) {
    ForEachDrawnTopic([this](const auto& topic) { AddDecoder(topic); });
    thread_ = std::thread([this] { Run(); });
  }
  ~ReplaySource() override { Stop(); }
  void Stop() override {
    {
      std::lock_guard<std::mutex> lock(wake_mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
  }

 private:
  // A sample decoded, to apply under the picture's lock; `stamp_ns` is a fleet state's time.
  struct Decoded {
    std::function<void(FleetPicture&, Now)> apply;
    std::optional<std::uint64_t> stamp_ns;
  };
  using Decoder = std::function<Result<Decoded>(const std::vector<std::uint8_t>&)>;

  template <typename T>
  void AddDecoder(const transport::Topic<T>& topic) {
    decoders_[std::string(topic.name)] = [](const std::vector<std::uint8_t>& cdr) -> Result<Decoded> {
      auto m = transport::DecodeCdr<T>(cdr);
      if (!m) return m.errors();
      Decoded d;
      if constexpr (std::is_same_v<T, msgs::FleetState>) d.stamp_ns = m->stamp_ns;
      d.apply = [m = std::move(*m)](FleetPicture& p, Now now) { Apply(p, m, now); };
      return d;
    };
  }

  // Until simulated time `stamp_ns` is due (false: stopped meanwhile).
  bool Pace(std::uint64_t stamp_ns) {
    if (speed_ <= 0) return !stop_;
    if (!first_stamp_) first_stamp_ = stamp_ns;
    // A year at most: a corrupt stamp must not overflow the clock's arithmetic.
    const double due_s =
        std::min(static_cast<double>(stamp_ns - std::min(stamp_ns, *first_stamp_)) * 1e-9 / speed_, 86400.0 * 365);
    const auto due = started_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(due_s));
    std::unique_lock<std::mutex> lock(wake_mutex_);
    return !wake_.wait_until(lock, due, [this] { return stop_.load(); });
  }

  void Run() {
    std::set<std::string> reported;
    started_ = std::chrono::steady_clock::now();
    for (const RecordedSample& s : recording_.samples) {
      auto decoder = decoders_.find(s.topic);
      if (decoder == decoders_.end()) continue;
      Result<Decoded> d = decoder->second(s.cdr);
      if (!d) {
        if (reported.insert(s.topic).second) {
          service::Log("vfleet-view", "a recorded " + s.topic + " sample does not decode (skipped; said once per topic): " +
                                          ToString(d.errors()));
        }
        continue;
      }
      if (d->stamp_ns && !Pace(*d->stamp_ns)) return;
      {
        std::lock_guard<std::mutex> lock(wake_mutex_);
        if (stop_) return;
      }
      std::lock_guard<std::mutex> lock(shared_.mutex);
      d->apply(shared_.picture, SystemClock().Now());
    }
    service::Log("vfleet-view", "the recording has played to its end (" + std::to_string(recording_.samples.size()) +
                                    " messages)");
  }

  Recording recording_;
  double speed_;
  SharedPicture& shared_;
  std::map<std::string, Decoder> decoders_;
  std::optional<std::uint64_t> first_stamp_;
  std::chrono::steady_clock::time_point started_;
  std::mutex wake_mutex_;
  std::condition_variable wake_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

struct Collect final : record::McapVisitor {
  std::map<std::uint16_t, std::string> topics;
  std::vector<RecordedSample> samples;
  void OnChannel(const record::McapChannel& c) override { topics[c.id] = c.topic; }
  void OnMessage(const record::McapMessage& m) override { samples.push_back({topics[m.channel_id], m.data}); }
};

}  // namespace

std::unique_ptr<PictureSource> StartLiveSource(std::unique_ptr<transport::Bus> bus, SharedPicture& shared) {
  return std::make_unique<LiveSource>(std::move(bus), shared);
}

Result<Recording> ReadRecording(const std::string& path) {
  Collect collect;
  auto report = record::ReadMcap(path, collect);
  if (!report) return report.errors();
  Recording r{std::move(collect.samples), ""};
  if (!report->truncated.empty()) r.note = path + " ends early (" + report->truncated + "): played up to there";
  return r;
}

std::unique_ptr<PictureSource> StartReplaySource(Recording recording, double speed, SharedPicture& shared) {
  return std::make_unique<ReplaySource>(std::move(recording), speed, shared);
}

}  // namespace vfleet::view
