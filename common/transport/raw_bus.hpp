#pragma once
// The bus as a recorder and a replayer see it: samples as CDR bytes exactly as they travel (the
// 4-byte encapsulation header first), for every topic of topics.hpp, without converting them to
// messages. A RawBus is a participant of its own (Fast DDS registers one type support per type
// name and participant, so raw and typed endpoints of one type cannot share one).
//
// DecodeCdr turns recorded bytes back into a message, with the checks a typed reader makes (wire
// bounds, enum ranges): a recording is untrusted input.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/core/result.hpp"
#include "common/transport/bus.hpp"

namespace vfleet::transport {

struct RawSample {
  std::vector<std::uint8_t> cdr;
  std::uint64_t source_ns = 0;    // the writer's source timestamp (wall clock)
  std::uint64_t received_ns = 0;  // when this participant received it (wall clock)
};

class RawReader {
 public:
  virtual ~RawReader() = default;
  // Every sample received since the last Take(), oldest first (beyond 65536 unread the oldest
  // are dropped and counted in dropped()).
  virtual std::vector<RawSample> Take() = 0;
  virtual int matched_writers() const = 0;
  virtual std::uint64_t dropped() const = 0;
  // Samples the middleware says this reader will never get (a writer's history moved on before
  // they were delivered: the reader fell behind a KEEP_LAST writer).
  virtual std::uint64_t lost() const = 0;
};

class RawWriter : public WriterBase {
 public:
  // Writes the bytes as they are, once the backend has checked they decode as the topic's type.
  virtual Result<bool> Write(const std::vector<std::uint8_t>& cdr) = 0;
};

#define VFLEET_DECLARE_RAW_ENDPOINTS(Message)                                              \
  virtual std::unique_ptr<RawReader> CreateRawReader(const Topic<msgs::Message>& topic) = 0; \
  virtual std::unique_ptr<RawWriter> CreateRawWriter(const Topic<msgs::Message>& topic) = 0;

class RawBus {
 public:
  virtual ~RawBus() = default;
  // As Bus's factories; a reader's partition may be a wildcard ("*": every non-default one).
  VFLEET_FOR_EACH_TOPIC_MESSAGE(VFLEET_DECLARE_RAW_ENDPOINTS)
  virtual bool Wait(std::chrono::nanoseconds timeout) = 0;
  virtual std::string transport_description() const = 0;
};

#undef VFLEET_DECLARE_RAW_ENDPOINTS

// As CreateBus, with the same transport and security checks.
Result<std::unique_ptr<RawBus>> CreateRawBus(const BusOptions& options);

// The IDL type of each message ("vfleet::wire::VehicleState"), as both generators name it.
template <typename T>
const char* WireTypeName();

// The text of idl/vfleet.idl, which defines every wire type (MCAP's "omgidl" schema encoding).
const char* WireIdlText();

// "" when an MCAP schema of vfleet's is this program's wire contract (each holds the whole IDL),
// else a note on why its messages may not decode here, for the error that says they do not.
inline std::string OtherWireContract(const std::string& schema_name, const std::string& encoding,
                                     const std::string& idl) {
  if (encoding != "omgidl" || idl == WireIdlText()) return {};
  return "the recording's schema '" + schema_name + "' is another version of idl/vfleet.idl than this program's "
         "(a recording by another vfleet version)";
}

// `cdr` as a message of type T; an error says what is wrong with it.
template <typename T>
Result<T> DecodeCdr(const std::vector<std::uint8_t>& cdr);

#define VFLEET_DECLARE_RAW_FUNCTIONS(Message)      \
  template <>                                      \
  const char* WireTypeName<msgs::Message>();       \
  template <>                                      \
  Result<msgs::Message> DecodeCdr<msgs::Message>(const std::vector<std::uint8_t>& cdr);
VFLEET_FOR_EACH_TOPIC_MESSAGE(VFLEET_DECLARE_RAW_FUNCTIONS)
#undef VFLEET_DECLARE_RAW_FUNCTIONS

}  // namespace vfleet::transport
