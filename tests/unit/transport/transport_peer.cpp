// The other process of the transport tests. Modes:
//   transport_peer publish DOMAIN all|transient-local
//       prints "matched" once every writer has matched a reader, writes every topic's sample
//       when stdin says "go" (the test's readers have matched too), prints "published", then
//       stays until stdin closes so that reliable delivery can finish;
//   transport_peer offer DOMAIN all|transient-local
//       writes every topic's sample at once, before anyone listens (a late joiner's source),
//       prints "published", then stays until stdin closes;
//   transport_peer expect DOMAIN all|transient-local
//       prints "ready" once every reader has matched a writer, then waits for every topic's
//       sample and exits.
// Exit codes: 0 done, 2 bad usage, 3 could not start the bus, 4 nothing matched or arrived in
// time, 5 a write failed. Progress goes to stdout, which the test reads.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

#include "common/transport/bus.hpp"
#include "tests/unit/transport/topic_exchange.hpp"

namespace {

using vfleet::transport::test::SampleReaders;
using vfleet::transport::test::SampleWriters;
using vfleet::transport::test::Topics;

// Shorter than the test's own patience, so that the test sees this process's verdict.
constexpr auto kPatience = std::chrono::seconds(10);

// Writes every sample, says "published", and stays until the test has what it needs (it closes
// our stdin), so that reliable delivery can finish.
int WriteAllAndStay(SampleWriters& writers) {
  if (const std::string error = writers.WriteAll(); !error.empty()) {
    std::cout << "write failed: " << error << std::endl;
    return 5;
  }
  std::cout << "published" << std::endl;
  for (int c = std::getchar(); c != EOF; c = std::getchar()) {
  }
  return 0;
}

int Publish(vfleet::transport::Bus& bus, Topics which) {
  SampleWriters writers(bus, which);
  if (!writers.WaitMatched(bus, std::chrono::steady_clock::now() + kPatience)) {
    std::cout << "no reader matched in time" << std::endl;
    return 4;
  }
  std::cout << "matched" << std::endl;
  std::string line;
  if (!std::getline(std::cin, line) || line != "go") {
    std::cout << "no go from the test" << std::endl;
    return 4;
  }
  return WriteAllAndStay(writers);
}

int Offer(vfleet::transport::Bus& bus, Topics which) {
  SampleWriters writers(bus, which);
  return WriteAllAndStay(writers);
}

int Expect(vfleet::transport::Bus& bus, Topics which) {
  SampleReaders readers(bus, which);
  if (!readers.WaitMatched(bus, std::chrono::steady_clock::now() + kPatience)) {
    std::cout << "no writer matched in time" << std::endl;
    return 4;
  }
  std::cout << "ready" << std::endl;
  if (!readers.WaitAll(bus, std::chrono::steady_clock::now() + kPatience)) {
    std::cout << "missing: " << readers.missing() << std::endl;
    return 4;
  }
  std::cout << "received all, rejected " << readers.rejected() << std::endl;
  return readers.rejected() == 0 ? 0 : 4;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string mode = argc == 4 ? argv[1] : "";
    const std::string topics = argc == 4 ? argv[3] : "";
    if ((mode != "publish" && mode != "offer" && mode != "expect") ||
        (topics != "all" && topics != "transient-local")) {
      std::cerr << "usage: transport_peer publish|offer|expect DOMAIN all|transient-local\n";
      return 2;
    }
    vfleet::transport::BusOptions options;
    options.domain_id = std::atoi(argv[2]);
    options.participant_name = "transport_peer";
    auto bus = vfleet::transport::CreateBus(options);
    if (!bus) {
      std::cout << "CreateBus: " << vfleet::ToString(bus.errors()) << std::endl;
      return 3;
    }
    std::cout << "bus: " << vfleet::transport::BackendName() << ", " << (*bus)->transport_description()
              << std::endl;
    const Topics which = topics == "all" ? Topics::kAll : Topics::kTransientLocal;
    if (mode == "publish") return Publish(**bus, which);
    if (mode == "offer") return Offer(**bus, which);
    return Expect(**bus, which);
  } catch (const std::exception& e) {
    std::cout << "error: " << e.what() << std::endl;
    return 1;
  }
}
