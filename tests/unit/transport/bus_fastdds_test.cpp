// Bus cases that only hold for the Fast DDS backend: its transport description, sockets bound to
// 127.0.0.1 only, and rejection (counted) of a raw Fast DDS writer's impossible value.
#include <catch2/catch.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>


#include "common/transport/bus.hpp"
#include "tests/unit/transport/bus_test_support.hpp"
#include "tests/unit/transport/peer_cases.hpp"
#include "tests/support/sample_messages.hpp"

namespace vfleet::transport::test {
namespace {

using Catch::Matchers::Contains;

TEST_CASE("the bus reports the transport it verified", "[transport][bus][integration]") {
  auto bus = MakeBus("describe");
  CHECK_THAT(bus->transport_description(), Contains("UDPv4 on 127.0.0.1"));
  CHECK_THAT(bus->transport_description(), Contains("[verified]"));
}

// The UDP sockets this process owns, as "address:port" in /proc/net/udp's hex form (0100007F is
// 127.0.0.1), from both /proc/net/udp and /proc/net/udp6.
std::vector<std::string> OwnUdpSockets() {
  std::set<std::string> inodes;
  for (const auto& fd : std::filesystem::directory_iterator("/proc/self/fd")) {
    std::error_code ec;
    const std::string target = std::filesystem::read_symlink(fd.path(), ec).string();
    if (!ec && target.rfind("socket:[", 0) == 0) inodes.insert(target.substr(8, target.size() - 9));
  }
  std::vector<std::string> sockets;
  for (const char* table : {"/proc/net/udp", "/proc/net/udp6"}) {
    std::ifstream in(table);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string slot, local, remote, state, queues, timer, retransmits, uid, timeout, inode;
      fields >> slot >> local >> remote >> state >> queues >> timer >> retransmits >> uid >> timeout >> inode;
      if (inodes.count(inode) != 0) sockets.push_back(local);
    }
  }
  return sockets;
}

TEST_CASE("a bus binds its UDP sockets to 127.0.0.1 only", "[transport][bus][integration]") {
  {
    // The helper itself sees a socket bound to every interface (bound only: nothing is sent).
    const int probe = ::socket(AF_INET, SOCK_DGRAM, 0);
    REQUIRE(probe >= 0);
    sockaddr_in any{};
    any.sin_family = AF_INET;
    any.sin_addr.s_addr = htonl(INADDR_ANY);
    REQUIRE(::bind(probe, reinterpret_cast<sockaddr*>(&any), sizeof any) == 0);
    const auto seen = OwnUdpSockets();
    ::close(probe);
    CHECK(std::any_of(seen.begin(), seen.end(),
                      [](const std::string& s) { return s.rfind("00000000:", 0) == 0; }));
  }
  auto bus = MakeBus("sockets");
  auto writer = MakeWriter(*bus, kVehicleStateTopic);
  auto reader = MakeReader(*bus, kVehicleStateTopic);
  const std::vector<std::string> sockets = OwnUdpSockets();
  REQUIRE_FALSE(sockets.empty());
  for (const auto& local : sockets) {
    INFO("socket bound to " << local << " (hex address:port)");
    CHECK(local.rfind("0100007F:", 0) == 0);
  }
}

// A raw Fast DDS writer (as another vendor or a broken peer would be, in bad_sample_peer) sending
// an enumerator the IDL does not have: the bus counts the sample in rejected(), does not deliver
// it, and delivers the good one after it.
TEST_CASE("a received sample with an out-of-range enumerator is rejected and counted",
          "[transport][bus][integration]") {
  CHECK(OnlyTheGoodSampleArrives(VFLEET_BAD_SAMPLE_PEER) == 1);
}

}  // namespace
}  // namespace vfleet::transport::test
