// vfleet-bench-ddsping: the raw Fast DDS round-trip baseline for the control loop.
//
// The ping process writes a VehicleState (generated wire type, Fast DDS API directly: no bus, no
// conversion) and waits on a condition variable, signalled by its reader's listener, for the
// ActuatorCommand answering that step; the pong process (this program started again with
// --pong) answers each state. Same topics, QoS (common/transport/topics.hpp through the
// backend's MakeWriterQos/MakeReaderQos) and loopback profile (loaded and verified the way the
// bus does) as the real system, so the boat's measured loop latency can be set against it.
//
// The pong answers from its listener by default (one thread hand-off per round trip, in the
// ping); --pong-thread makes it hand each state to its main thread first, as a service on the
// bus does (two hand-offs).

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "common/transport/fastdds/endpoint_qos.hpp"
#include "common/transport/fastdds/profile.hpp"
#include "common/transport/fastdds/transport_check.hpp"
#include "common/transport/topics.hpp"
#include "vfleet_wire/vfleetPubSubTypes.h"

extern char** environ;

namespace {

namespace dds = eprosima::fastdds::dds;
namespace fastdds = vfleet::transport::fastdds;
namespace wire = vfleet::wire;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;
using Clock = std::chrono::steady_clock;

struct Options {
  int rounds = 20000;
  int warmup = 1000;
  int domain = -1;  // -1: derived from the pid, away from the tests' and services' ids
  std::string profile;
  bool pong = false;
  bool pong_thread = false;
};

constexpr const char* kUsage =
    "usage: vfleet-bench-ddsping [--rounds N] [--warmup N] [--domain ID] [--profile FILE] [--pong-thread]\n"
    "Raw Fast DDS ping-pong (VehicleState -> ActuatorCommand) between this process and a pong\n"
    "process it starts; prints round-trip p50/p90/p99 in microseconds.\n"
    "  --rounds N      measured round trips (default 20000)\n"
    "  --warmup N      round trips before measuring (default 1000)\n"
    "  --domain ID     DDS domain id (default 200 + pid % 30)\n"
    "  --profile FILE  Fast DDS profile (default: $VFLEET_DDS_PROFILE, else "
    "deploy/dds/fastdds-loopback.xml);\n"
    "                  it must pass the bus's loopback check\n"
    "  --pong-thread   the pong answers from its main thread instead of its listener\n";

// Throws std::invalid_argument on bad usage (exit 2).
Options Parse(int argc, char** argv) {
  Options o;
  auto number = [&](int& i) {
    if (i + 1 >= argc) throw std::invalid_argument(std::string(argv[i]) + " needs a value");
    return std::stoi(argv[++i]);
  };
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--rounds") {
      o.rounds = number(i);
    } else if (arg == "--warmup") {
      o.warmup = number(i);
    } else if (arg == "--domain") {
      o.domain = number(i);
    } else if (arg == "--profile") {
      if (i + 1 >= argc) throw std::invalid_argument("--profile needs a value");
      o.profile = argv[++i];
    } else if (arg == "--pong") {
      o.pong = true;
    } else if (arg == "--pong-thread") {
      o.pong_thread = true;
    } else {
      throw std::invalid_argument("unknown argument '" + arg + "'");
    }
  }
  if (o.rounds < 1 || o.warmup < 0) throw std::invalid_argument("--rounds must be >= 1 and --warmup >= 0");
  if (o.domain < 0) o.domain = 200 + static_cast<int>(::getpid() % 30);
  return o;
}

void Check(bool ok, const std::string& what) {
  if (!ok) throw std::runtime_error(what + " failed");
}

// The latest sample of one type, handed from a listener to a waiting thread.
template <typename Sample>
class Mailbox final : public dds::DataReaderListener {
 public:
  void on_data_available(dds::DataReader* reader) override {
    Sample sample;
    dds::SampleInfo info;
    bool got = false;
    while (reader->take_next_sample(&sample, &info) == ReturnCode::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::lock_guard<std::mutex> lock(mutex_);
      latest_ = sample;
      got = true;
    }
    if (got) changed_.notify_one();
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

wire::ActuatorCommand AnswerTo(const wire::VehicleState& state) {
  wire::ActuatorCommand command;
  command.vehicle_id(state.vehicle_id());
  command.stamp_ns(state.stamp_ns());
  command.step(state.step());
  command.thrust_n(1.0);
  return command;
}

// The pong's listener: answers each state from the middleware thread once a writer is set, the
// way ddsperf and docs/dds.md's fast_pp do; until then (or in --pong-thread mode) it
// hands states to a Mailbox.
class Echo final : public dds::DataReaderListener {
 public:
  void on_data_available(dds::DataReader* reader) override {
    dds::DataWriter* writer = writer_.load();
    if (writer == nullptr) return mailbox_.on_data_available(reader);
    wire::VehicleState state;
    dds::SampleInfo info;
    while (reader->take_next_sample(&state, &info) == ReturnCode::RETCODE_OK) {
      if (!info.valid_data) continue;
      wire::ActuatorCommand command = AnswerTo(state);
      writer->write(&command);
    }
  }

  std::atomic<dds::DataWriter*> writer_{nullptr};
  Mailbox<wire::VehicleState> mailbox_;
};

// Deletes a participant and everything in it, also when Endpoints' constructor throws halfway.
struct OwnedParticipant {
  dds::DomainParticipant* get = nullptr;
  OwnedParticipant() = default;
  OwnedParticipant(const OwnedParticipant&) = delete;
  OwnedParticipant& operator=(const OwnedParticipant&) = delete;
  ~OwnedParticipant() {
    if (get == nullptr) return;
    if (get->delete_contained_entities() != ReturnCode::RETCODE_OK ||
        dds::DomainParticipantFactory::get_instance()->delete_participant(get) != ReturnCode::RETCODE_OK) {
      std::fprintf(stderr, "vfleet-bench-ddsping: deleting the participant failed\n");
    }
  }
};

// One participant from the verified profile, with one writer and one reader.
class Endpoints {
 public:
  Endpoints(const Options& o, const std::string& name, bool ping, dds::DataReaderListener* listener) {
    auto loaded = fastdds::LoadProfile(o.profile.empty() ? fastdds::ResolveProfilePath({}) : o.profile);
    if (!loaded) throw std::invalid_argument(vfleet::ToString(loaded.errors()));
    auto verified = fastdds::VerifyTransport(*loaded, false);
    if (!verified) throw std::invalid_argument(vfleet::ToString(verified.errors()));
    description = *verified;
    dds::DomainParticipantQos qos = loaded->qos;
    qos.name(name);
    auto* factory = dds::DomainParticipantFactory::get_instance();
    participant_.get = factory->create_participant(o.domain, qos);
    Check(participant_.get != nullptr, "create_participant");

    dds::TypeSupport state_type(new wire::VehicleStatePubSubType());
    dds::TypeSupport command_type(new wire::ActuatorCommandPubSubType());
    Check(state_type.register_type(participant_.get) == ReturnCode::RETCODE_OK, "register VehicleState");
    Check(command_type.register_type(participant_.get) == ReturnCode::RETCODE_OK, "register ActuatorCommand");
    const auto& state_topic = vfleet::transport::kVehicleStateTopic;
    const auto& command_topic = vfleet::transport::kActuatorCommandTopic;
    dds::Topic* states = participant_.get->create_topic(std::string(state_topic.name),
                                                        state_type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    dds::Topic* commands = participant_.get->create_topic(
        std::string(command_topic.name), command_type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    Check(states != nullptr && commands != nullptr, "create_topic");
    dds::Publisher* publisher = participant_.get->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_.get->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    Check(publisher != nullptr && subscriber_ != nullptr, "create_publisher/subscriber");

    // The ping writes states and reads commands; the pong the other way round.
    dds::Topic* out = ping ? states : commands;
    dds::Topic* in = ping ? commands : states;
    const auto& out_qos = ping ? state_topic.qos : command_topic.qos;
    const auto& in_qos = ping ? command_topic.qos : state_topic.qos;
    const auto out_size = (ping ? state_type : command_type)->m_typeSize;
    const auto in_size = (ping ? command_type : state_type)->m_typeSize;
    writer = publisher->create_datawriter(out, fastdds::MakeWriterQos(out_qos, out_size));
    reader = subscriber_->create_datareader(in, fastdds::MakeReaderQos(in_qos, in_size), listener,
                                            dds::StatusMask::data_available());
    Check(writer != nullptr && reader != nullptr, "create_datawriter/datareader");
  }

  ~Endpoints() {
    // The reader first: its listener may be answering through the writer.
    if (reader != nullptr && subscriber_->delete_datareader(reader) != ReturnCode::RETCODE_OK) {
      std::fprintf(stderr, "vfleet-bench-ddsping: deleting the reader failed\n");
    }
  }
  Endpoints(const Endpoints&) = delete;
  Endpoints& operator=(const Endpoints&) = delete;

  bool Matched() const {
    dds::PublicationMatchedStatus pub;
    dds::SubscriptionMatchedStatus sub;
    return writer->get_publication_matched_status(pub) == ReturnCode::RETCODE_OK && pub.current_count > 0 &&
           reader->get_subscription_matched_status(sub) == ReturnCode::RETCODE_OK && sub.current_count > 0;
  }

  std::string description;
  dds::DataWriter* writer = nullptr;
  dds::DataReader* reader = nullptr;

 private:
  OwnedParticipant participant_;
  dds::Subscriber* subscriber_ = nullptr;
};

// Blocks until stdin closes: the ping closes it when done, or dies.
void WaitForStdinEof() {
  for (int c = std::getchar(); c != EOF; c = std::getchar()) {
  }
}

int Pong(const Options& o) {
  Echo echo;
  Endpoints endpoints(o, "ddsping-pong", false, &echo);
  if (!o.pong_thread) {
    echo.writer_.store(endpoints.writer);
    WaitForStdinEof();
    echo.writer_.store(nullptr);
    return 0;
  }
  // A thread watches stdin so that the main thread can answer states until the ping is done.
  std::atomic<bool> done{false};
  std::thread eof([&] {
    WaitForStdinEof();
    done.store(true);
  });
  while (!done.load()) {
    if (auto state = echo.mailbox_.WaitFor([](const auto&) { return true; }, std::chrono::milliseconds(50))) {
      wire::ActuatorCommand command = AnswerTo(*state);
      endpoints.writer->write(&command);
    }
  }
  eof.join();
  return 0;
}

// Starts this program again as the pong, its stdin a pipe whose closing ends it.
struct PongProcess {
  pid_t pid = -1;
  int stdin_fd = -1;

  explicit PongProcess(const Options& o) {
    int fds[2];
    Check(::pipe(fds) == 0, "pipe");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[1]);
    std::vector<std::string> args = {"/proc/self/exe", "--pong", "--domain", std::to_string(o.domain)};
    if (!o.profile.empty()) args.insert(args.end(), {"--profile", o.profile});
    if (o.pong_thread) args.emplace_back("--pong-thread");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int rc = ::posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[0]);
    stdin_fd = fds[1];
    Check(rc == 0, "starting the pong process");
  }
  int Finish() {
    if (stdin_fd >= 0) ::close(stdin_fd);
    stdin_fd = -1;
    int status = 0;
    if (pid > 0 && ::waitpid(pid, &status, 0) == pid && WIFEXITED(status)) return WEXITSTATUS(status);
    return 1;
  }
  ~PongProcess() {
    if (pid > 0 && stdin_fd >= 0) Finish();
  }
  PongProcess(const PongProcess&) = delete;
  PongProcess& operator=(const PongProcess&) = delete;
};

double Percentile(const std::vector<double>& sorted, double p) {
  const auto index = static_cast<std::size_t>(p * static_cast<double>(sorted.size() - 1) + 0.5);
  return sorted[std::min(index, sorted.size() - 1)];
}

int Ping(const Options& o) {
  Mailbox<wire::ActuatorCommand> commands;
  Endpoints endpoints(o, "ddsping-ping", true, &commands);
  PongProcess pong(o);

  wire::VehicleState state;
  state.vehicle_id("boat-00");
  state.kind(wire::VEHICLE_MOTORBOAT);
  state.fleet_count(1);
  // Matching is asymmetric and a volatile sample sent before both sides know each other is
  // lost: re-send the first state until it is answered.
  const auto match_deadline = Clock::now() + std::chrono::seconds(20);
  for (;;) {
    if (Clock::now() > match_deadline) throw std::runtime_error("the pong never answered");
    if (!endpoints.Matched()) {
      commands.WaitFor([](const auto&) { return false; }, std::chrono::milliseconds(5));
      continue;
    }
    state.step(0);
    Check(endpoints.writer->write(&state), "write");
    if (commands.WaitFor([](const auto& c) { return c.step() == 0; }, std::chrono::milliseconds(200))) break;
  }

  std::vector<double> rtt_us;
  rtt_us.reserve(static_cast<std::size_t>(o.rounds));
  int lost = 0;
  const std::uint64_t total = static_cast<std::uint64_t>(o.warmup) + static_cast<std::uint64_t>(o.rounds);
  for (std::uint64_t step = 1; step <= total; ++step) {
    state.step(step);
    const auto sent = Clock::now();
    state.stamp_ns(static_cast<std::uint64_t>(sent.time_since_epoch().count()));
    Check(endpoints.writer->write(&state), "write");
    const auto answer =
        commands.WaitFor([step](const auto& c) { return c.step() >= step; }, std::chrono::seconds(1));
    const auto received = Clock::now();
    if (!answer) {
      ++lost;
      continue;
    }
    if (step > static_cast<std::uint64_t>(o.warmup)) {
      rtt_us.push_back(std::chrono::duration<double, std::micro>(received - sent).count());
    }
  }
  const int pong_status = pong.Finish();

  std::sort(rtt_us.begin(), rtt_us.end());
  double mean = 0;
  for (double v : rtt_us) mean += v;
  mean /= static_cast<double>(rtt_us.size());
  std::printf(
      "vfleet-bench-ddsping: raw Fast DDS round trip VehicleState -> ActuatorCommand, reliable KEEP_LAST "
      "%d\n",
      vfleet::transport::kVehicleStateTopic.qos.history_depth);
  std::printf("  transport: %s\n", endpoints.description.c_str());
  std::printf("  domain %d, pong answers from its %s, %zu round trips after %d warm-up, %d lost\n", o.domain,
              o.pong_thread ? "main thread" : "listener", rtt_us.size(), o.warmup, lost);
  std::printf("  RTT us: p50 %.1f  p90 %.1f  p99 %.1f  max %.1f  mean %.1f\n", Percentile(rtt_us, 0.50),
              Percentile(rtt_us, 0.90), Percentile(rtt_us, 0.99), rtt_us.back(), mean);
  return lost == 0 && pong_status == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  try {
    for (int i = 1; i < argc; ++i) {
      if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
        std::fputs(kUsage, stdout);
        return 0;
      }
    }
    options = Parse(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vfleet-bench-ddsping: %s\n%s", e.what(), kUsage);
    return 2;
  }
  try {
    return options.pong ? Pong(options) : Ping(options);
  } catch (const std::invalid_argument& e) {  // the profile was refused
    std::fprintf(stderr, "vfleet-bench-ddsping: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vfleet-bench-ddsping: %s\n", e.what());
    return 1;
  }
}
