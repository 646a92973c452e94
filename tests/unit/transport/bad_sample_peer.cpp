// A raw Fast DDS writer, as another vendor or a broken peer would be: it sends a BoatStatus whose
// mode is an enumerator the IDL does not have (Fast DDS's serializer lets it through), then a
// good BoatStatus of another instance (so KEEP_LAST 1 cannot hide the bad one).
//   bad_sample_peer DOMAIN
// prints "matched" once a reader matched, "published" after both writes, then stays until stdin
// closes. Exit codes: 0 done, 2 bad usage, 3 no participant, 4 no reader in time, 5 a write failed.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "common/transport/fastdds/endpoint_qos.hpp"
#include "common/transport/fastdds/profile.hpp"
#include "common/transport/fastdds/transport_check.hpp"
#include "common/transport/fastdds/wire_types.hpp"
#include "tests/support/sample_messages.hpp"

namespace {

namespace dds = eprosima::fastdds::dds;
namespace fastdds = vfleet::transport::fastdds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

int Run(int domain) {
  // The same verified loopback profile as every bus: this raw participant stays on 127.0.0.1 too.
  auto loaded = fastdds::LoadProfile(fastdds::ResolveProfilePath({}));
  if (!loaded || !fastdds::VerifyTransport(*loaded, false)) {
    std::cout << "profile refused" << std::endl;
    return 3;
  }
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipant* raw = factory->create_participant(domain, loaded->qos);
  if (raw == nullptr) return 3;
  dds::TypeSupport type(new vfleet::wire::BoatStatusPubSubType());
  type.register_type(raw);
  const auto& topic_info = vfleet::transport::kBoatStatusTopic;
  dds::Topic* topic = raw->create_topic(std::string(topic_info.name), type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  dds::Publisher* publisher = raw->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  dds::DataWriter* writer =
      topic == nullptr || publisher == nullptr
          ? nullptr
          : publisher->create_datawriter(topic, fastdds::MakeWriterQos(topic_info.qos, type->m_typeSize));
  int status = 0;
  if (writer == nullptr) {
    status = 3;
  } else {
    // Poll the matched count (a condition with a deadline, not a fixed wait).
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    dds::PublicationMatchedStatus matched;
    while ((writer->get_publication_matched_status(matched) != ReturnCode::RETCODE_OK ||
            matched.current_count == 0) &&
           std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (matched.current_count == 0) {
      std::cout << "no reader matched in time" << std::endl;
      status = 4;
    } else {
      std::cout << "matched" << std::endl;
      vfleet::wire::BoatStatus bad = *fastdds::ToWire(vfleet::transport::test::SampleBoatStatus());
      bad.mode(static_cast<vfleet::wire::BoatMode>(9));
      vfleet::wire::BoatStatus good = *fastdds::ToWire(vfleet::transport::test::SampleBoatStatus());
      good.vehicle_id("boat-08");
      if (!writer->write(&bad) || !writer->write(&good)) {
        status = 5;
      } else {
        std::cout << "published" << std::endl;
        for (int c = std::getchar(); c != EOF; c = std::getchar()) {
        }
      }
    }
  }
  raw->delete_contained_entities();
  factory->delete_participant(raw);
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: bad_sample_peer DOMAIN\n";
    return 2;
  }
  return Run(std::atoi(argv[1]));
}
