// The Cyclone DDS backend of raw_bus.hpp: CreateRawBus and DecodeCdr.
//
// DecodeCdr needs no participant: Cyclone's own CDR stream functions check (normalize) and read
// the bytes with the ops of the type's generated descriptor, which a minimal sertype carries.

#include "common/transport/raw_bus.hpp"

#include <dds/ddsi/ddsi_cdrstream.h>

#include <cstring>

#include "common/transport/cyclonedds/raw.hpp"

namespace vfleet::transport {

namespace {

#define VFLEET_OVERRIDE_RAW_ENDPOINTS(Message)                                                 \
  std::unique_ptr<RawReader> CreateRawReader(const Topic<msgs::Message>& topic) override {   \
    return std::make_unique<cyclonedds::CycloneRawReader<msgs::Message>>(participant_, topic); \
  }                                                                                          \
  std::unique_ptr<RawWriter> CreateRawWriter(const Topic<msgs::Message>& topic) override {   \
    return std::make_unique<cyclonedds::CycloneRawWriter<msgs::Message>>(participant_, topic); \
  }

class CycloneRawBus final : public RawBus {
 public:
  explicit CycloneRawBus(std::shared_ptr<cyclonedds::Participant> participant) : participant_(std::move(participant)) {}
  VFLEET_FOR_EACH_TOPIC_MESSAGE(VFLEET_OVERRIDE_RAW_ENDPOINTS)
  bool Wait(std::chrono::nanoseconds timeout) override { return participant_->notifier().Wait(timeout); }
  std::string transport_description() const override { return participant_->transport_description(); }

 private:
  std::shared_ptr<cyclonedds::Participant> participant_;
};

#undef VFLEET_OVERRIDE_RAW_ENDPOINTS

// Why `cdr` is not a plain-CDR (XCDR1) sample of `descriptor`'s type ("" if it is; then `sample`
// holds it, to be freed with dds_sample_free).
std::string ReadSample(const std::vector<std::uint8_t>& cdr, const dds_topic_descriptor_t& descriptor, void* sample) {
  if (cdr.size() < 4) return "shorter than the 4-byte CDR encapsulation header";
  if (cdr[0] != 0 || cdr[1] > 1) {
    return "encapsulation " + std::to_string(cdr[0]) + "/" + std::to_string(cdr[1]) + " is not plain CDR";
  }
  if (cdr.size() - 4 > UINT32_MAX) return "too large";
  ddsi_sertype_default type;
  std::memset(&type, 0, sizeof type);
  type.encoding_format = CDR_ENC_FORMAT_PLAIN;
  type.write_encoding_version = CDR_ENC_VERSION_1;
  type.type.size = descriptor.m_size;
  type.type.align = descriptor.m_align;
  type.type.flagset = descriptor.m_flagset;
  type.type.ops.nops = descriptor.m_nops;
  type.type.ops.ops = const_cast<std::uint32_t*>(descriptor.m_ops);
  std::vector<std::uint8_t> body(cdr.begin() + 4, cdr.end());  // normalize swaps in place
  const bool little = cdr[1] == 1;
  const bool bswap = little != (DDSRT_ENDIAN == DDSRT_LITTLE_ENDIAN);
  std::uint32_t actual = 0;
  if (!dds_stream_normalize(body.data(), static_cast<std::uint32_t>(body.size()), bswap, CDR_ENC_VERSION_1, &type,
                            false, &actual)) {
    return "does not decode as " + std::string(descriptor.m_typename);
  }
  dds_istream_t in;
  dds_istream_init(&in, actual, body.data(), CDR_ENC_VERSION_1);
  dds_stream_read_sample(&in, sample, &type);
  dds_istream_fini(&in);
  return {};
}

}  // namespace

Result<std::unique_ptr<RawBus>> CreateRawBus(const BusOptions& options) {
  auto participant = cyclonedds::Participant::Create(options);
  if (!participant) return participant.errors();
  return std::unique_ptr<RawBus>(std::make_unique<CycloneRawBus>(std::move(participant).value()));
}

#define VFLEET_DEFINE_DECODE(Message)                                                         \
  template <>                                                                                 \
  Result<msgs::Message> DecodeCdr<msgs::Message>(const std::vector<std::uint8_t>& cdr) {    \
    using Wire = cyclonedds::WireOf<msgs::Message>::Type;                                     \
    const dds_topic_descriptor_t& descriptor = cyclonedds::WireOf<msgs::Message>::Descriptor(); \
    Wire wire;                                                                                \
    std::memset(&wire, 0, sizeof wire);                                                       \
    const std::string why = ReadSample(cdr, descriptor, &wire);                               \
    if (!why.empty()) return Error{WireTypeName<msgs::Message>(), why};                       \
    auto value = cyclonedds::FromWire(wire);                                                  \
    dds_sample_free(&wire, &descriptor, DDS_FREE_CONTENTS);                                   \
    return value;                                                                             \
  }
VFLEET_FOR_EACH_TOPIC_MESSAGE(VFLEET_DEFINE_DECODE)
#undef VFLEET_DEFINE_DECODE

}  // namespace vfleet::transport
