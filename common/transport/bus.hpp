#pragma once
// The typed bus: what services see of the middleware. One Bus is one participant; its writers
// and readers are typed by the plain messages of common/msgs. Two implementations exist in every
// build: the DDS backend chosen by VFLEET_DDS at configure time (common/transport/fastdds/ or
// cyclonedds/: CreateBus; nothing else includes DDS), and the in-process bus of
// common/transport/memory/ for unit tests of the services' logic. Services take a Bus& and
// cannot tell them apart.
//
// Threading: readers buffer samples from middleware threads; Take() and Wait() are called from
// the service's own loop, so service logic is single-threaded and deterministic.

#include <chrono>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "common/core/result.hpp"
#include "common/transport/topics.hpp"

namespace vfleet::transport {

struct BusOptions {
  int domain_id = 0;                  // tests pick their own so that parallel runs don't meet
  std::string participant_name = "vfleet";
  // The middleware profile: Fast DDS XML (empty: $VFLEET_DDS_PROFILE, else the source tree's
  // deploy/dds/fastdds-loopback.xml) or Cyclone DDS XML (empty: $VFLEET_CYCLONEDDS_CONFIG, else
  // deploy/dds/cyclonedds-loopback.xml), whichever backend the build uses.
  std::string profile_path;
  // Only an explicit LAN profile may use non-loopback interfaces; otherwise the bus refuses to
  // start unless its transport is provably loopback-only.
  bool allow_lan = false;
  // DDS Security: a keystore made by vfleet-keys (empty: none) and the role whose identity this
  // participant holds (empty: participant_name). Authentication, access control and encryption
  // as the keystore's governance says; a LAN profile without it needs allow_insecure.
  std::string security_dir;
  std::string identity;
  bool allow_insecure = false;
  // "ADDR:PORT" of a Fast DDS discovery server (discovery_server.hpp) to be a client of, in
  // place of the profile's simple discovery; empty: the profile's. Cyclone DDS builds refuse it.
  std::string discovery_server;
};

// The middleware would not create an endpoint: its permissions (a secure participant), or QoS it
// refuses. A set-up error: the services exit 2 on it, which supervisors do not restart.
class EndpointRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What every writer does whatever it carries.
class WriterBase {
 public:
  virtual ~WriterBase() = default;
  virtual int matched_readers() const = 0;
  // Blocks until every matched reliable reader has acknowledged what was written, or timeout;
  // true if all did. Call before deleting a writer whose last samples must arrive.
  virtual bool WaitForAcknowledgments(std::chrono::nanoseconds timeout) = 0;
};

template <typename T>
class Writer : public WriterBase {
 public:
  // Refuses (returns an error, sends nothing) a value that breaks a wire bound.
  virtual Result<bool> Write(const T& value) = 0;
};

template <typename T>
class Reader {
 public:
  virtual ~Reader() = default;
  // Every sample received since the last Take(), oldest first. Samples that could not be
  // deserialized or converted, or that overflowed an unread buffer of 4096, are dropped and
  // counted in rejected().
  virtual std::vector<T> Take() = 0;
  virtual int matched_writers() const = 0;
  // Writers whose liveliness holds: on a topic with a liveliness lease (topics.hpp), a writer
  // whose process died or froze drops out within the lease; elsewhere the matched writers.
  virtual int alive_writers() const = 0;
  virtual std::uint64_t rejected() const = 0;
  // Whether a sample arriving on this reader ends the bus's Wait() (the default). A service
  // turns it off for samples it only needs at its next step (a boat's contact lists between
  // two states): they are buffered as ever and taken at the next wake-up, but each no longer
  // costs a context switch. Unread samples wake it again once kWakeBatch have piled up, and
  // turning it on with samples unread wakes Wait() at once, so nothing is left waiting.
  virtual void SetWakes(bool wakes) = 0;
  static constexpr std::size_t kWakeBatch = 256;
};

// X(Message) for every message type that has a topic in topics.hpp: Bus declares a writer and a
// reader factory for each, and the backends implement them with it.
#define VFLEET_FOR_EACH_TOPIC_MESSAGE(X) \
  X(VehicleState)                        \
  X(FleetState)                          \
  X(ActuatorCommand)                     \
  X(SimClock)                            \
  X(Wind)                                \
  X(ContactList)                         \
  X(Mission)                             \
  X(BoatStatus)                          \
  X(FleetCommand)                        \
  X(Heartbeat)                           \
  X(Event)

#define VFLEET_DECLARE_ENDPOINTS(Message)                                                         \
  virtual std::unique_ptr<Writer<msgs::Message>> CreateWriter(const Topic<msgs::Message>& topic) = 0; \
  virtual std::unique_ptr<Reader<msgs::Message>> CreateReader(const Topic<msgs::Message>& topic) = 0;

class Bus {
 public:
  virtual ~Bus() = default;

  // A writer or reader of `topic` on this participant. The bus must outlive it. They throw
  // (std::runtime_error) if the middleware refuses the endpoint, and std::invalid_argument for a
  // topic name already used with another message type: both are programming or set-up errors.
  VFLEET_FOR_EACH_TOPIC_MESSAGE(VFLEET_DECLARE_ENDPOINTS)

  // Blocks until any reader of this bus has received a sample since the last call returned,
  // or until timeout; true if woken by data.
  virtual bool Wait(std::chrono::nanoseconds timeout) = 0;
  // The same, but woken only once `samples` samples of waking readers have arrived: for a
  // service that knows how many answers it awaits (physics, the boats' commands of a step). One
  // wake-up instead of one per answer; false at the timeout with fewer.
  virtual bool WaitForSamples(std::size_t samples, std::chrono::nanoseconds timeout) = 0;
  // Human-readable description of the verified transport, e.g. "UDPv4 127.0.0.1, unicast only".
  virtual std::string transport_description() const = 0;
};

// The middleware this build runs on ("Fast DDS", "Cyclone DDS") and, for --help texts, what its
// profile option takes and where the default comes from.
std::string_view BackendName();
std::string ProfileOptionHelp();

// Creates the DDS bus, verifying in code that the loaded profile keeps traffic on loopback
// (unless options.allow_lan): a missing or broken profile is an error, never a silent fallback.
// A build without DDS (-DVFLEET_DDS=none) refuses with an error saying so.
Result<std::unique_ptr<Bus>> CreateBus(const BusOptions& options);

// What CreateBus verifies of the domain, profile and transport, without creating anything (no
// participant, no socket): the description of the verified transport, or why it is refused.
// Security is not part of it (security_policy.hpp checks a keystore).
Result<std::string> CheckTransport(const BusOptions& options);

#undef VFLEET_DECLARE_ENDPOINTS

// bus.CreateWriter(topic) / CreateReader(topic), the way services spell it.
template <typename T>
std::unique_ptr<Writer<T>> MakeWriter(Bus& bus, const Topic<T>& topic) {
  return bus.CreateWriter(topic);
}
template <typename T>
std::unique_ptr<Reader<T>> MakeReader(Bus& bus, const Topic<T>& topic) {
  return bus.CreateReader(topic);
}

}  // namespace vfleet::transport
