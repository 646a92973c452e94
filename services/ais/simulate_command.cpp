#include "services/ais/simulate_command.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <limits>
#include <ostream>
#include <thread>

#include "services/common/service_support.hpp"

namespace vfleet::ais_cli {
namespace {

// "HOST:PORT" with a dotted IPv4 host.
bool ParseUdp(const std::string& text, sockaddr_in& addr) {
  const std::size_t colon = text.rfind(':');
  if (colon == std::string::npos) return false;
  const std::string host = text.substr(0, colon), port = text.substr(colon + 1);
  if (port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos) return false;
  const int p = std::stoi(port);
  if (p < 1 || p > 65535) return false;
  addr = sockaddr_in{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(p));
  return inet_pton(AF_INET, host.c_str(), &addr.sin_addr) == 1;
}

}  // namespace

int RunSimulate(const SimulateOptions& options, std::ostream& out, std::ostream& err) {
  if (!options.paced && (!options.print || options.duration_s <= 0)) {
    err << "vfleet-ais simulate: --no-pace needs --print and a --duration\n";
    return 2;
  }
  sockaddr_in to{};
  int fd = -1;
  if (!options.print) {
    if (!ParseUdp(options.udp, to)) {
      err << "vfleet-ais simulate: --udp: expected IPV4:PORT, e.g. 127.0.0.1:10110, got '" << options.udp << "'\n";
      return 2;
    }
    fd = socket(AF_INET, SOCK_DGRAM, 0);
    if (fd < 0) {
      err << "vfleet-ais simulate: cannot open a UDP socket: " << std::strerror(errno) << '\n';
      return 1;
    }
  }
  service::InstallStopHandlers();
  ais::TrafficSimulator traffic(options.traffic);
  service::Log("vfleet-ais", std::to_string(traffic.vessels()) + " simulated vessels (seed " +
                                 std::to_string(options.traffic.seed) + ") to " +
                                 (options.print ? std::string("stdout") : "udp " + options.udp) +
                                 (options.duration_s > 0 ? " for " + service::Seconds(options.duration_s) + " s" : ""));
  using WallClock = std::chrono::steady_clock;
  const WallClock::time_point start = WallClock::now();
  std::size_t sent = 0, failed = 0, sent_at_report = 0;
  double next_report_s = 10.0;
  const double end_s = options.duration_s > 0 ? options.duration_s : std::numeric_limits<double>::infinity();
  for (;;) {
    if (service::StopRequested()) break;
    const double now_s =
        options.paced ? std::chrono::duration<double>(WallClock::now() - start).count() : end_s;
    for (const ais::TimedSentence& s : traffic.Until(std::min(now_s, end_s))) {
      if (options.print) {
        out << s.sentence << "\r\n";
      } else {
        const std::string datagram = s.sentence + "\r\n";
        if (sendto(fd, datagram.data(), datagram.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to) < 0) {
          if (failed++ == 0) {
            service::Log("vfleet-ais", "cannot send to udp " + options.udp + ": " + std::strerror(errno) +
                                           " (counted from now on)");
          }
          continue;
        }
      }
      ++sent;
    }
    if (options.print) out.flush();
    if (now_s >= next_report_s && options.paced) {
      service::Log("vfleet-ais", "t=" + service::Seconds(now_s) + " s: " + std::to_string(sent) + " sentences sent (" +
                                     std::to_string((sent - sent_at_report) / 10) + " a second)" +
                                     (failed ? ", " + std::to_string(failed) + " failed" : ""));
      sent_at_report = sent;
      next_report_s += 10.0;
    }
    if (now_s >= end_s) break;
    // Sleep until the next sentence is due (at most 100 ms, to notice a stop): pacing, not waiting
    // for an event.
    const double wait_s = std::min({traffic.next_due_s(), end_s, now_s + 0.1}) - now_s;
    if (wait_s > 0) std::this_thread::sleep_for(std::chrono::duration<double>(wait_s));
  }
  if (fd >= 0) close(fd);
  service::Log("vfleet-ais", std::to_string(sent) + " sentences sent" +
                                 (failed ? ", " + std::to_string(failed) + " failed" : "") +
                                 (service::StopRequested() ? " (stopped by signal)" : ""));
  return failed > 0 && sent == 0 ? 1 : 0;
}

}  // namespace vfleet::ais_cli
