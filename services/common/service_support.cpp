#include "services/common/service_support.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <mutex>

#include <sys/prctl.h>
#include <sys/time.h>
#include <unistd.h>

#include "common/transport/discovery_server.hpp"

namespace vfleet::service {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void OnStopSignal(int) { g_stop.store(true); }

}  // namespace

void AddDdsOptions(CLI::App& app, DdsOptions& options, const std::string& domain_help) {
  app.add_option("--domain", options.domain_id, domain_help)
      ->check(CLI::Range(0, 232));
  app.add_option("--dds-profile", options.profile, transport::ProfileOptionHelp());
  app.add_flag("--lan", options.lan, "Allow a LAN profile (traffic beyond loopback); off by default");
  app.add_option("--security", options.security,
                 "DDS Security: a keystore made by vfleet-keys (default $VFLEET_SECURITY; none if unset). "
                 "Every participant of a secure fleet needs it");
  app.add_option("--identity", options.identity,
                 "The keystore's role to hold (default this program's: shore, physics, ais, launch or boat-ID)");
  app.add_flag("--insecure", options.insecure, "With --lan: run without DDS Security on purpose");
  app.add_option("--discovery-server", options.discovery_server,
                 "Fast DDS builds: discover through the discovery server at ADDR:PORT (e.g. 192.168.1.10:11811) "
                 "instead of the profile's simple discovery; vfleet-launch runs that server itself and passes the "
                 "option on to every process (default $VFLEET_DISCOVERY_SERVER; none if unset)");
}

transport::BusOptions ToBusOptions(const DdsOptions& options, const std::string& participant_name) {
  transport::BusOptions bus_options;
  bus_options.domain_id = options.domain_id;
  bus_options.participant_name = participant_name;
  bus_options.profile_path = options.profile;
  bus_options.allow_lan = options.lan;
  bus_options.security_dir = options.security;
  if (bus_options.security_dir.empty()) {
    if (const char* env = std::getenv("VFLEET_SECURITY")) bus_options.security_dir = env;
  }
  bus_options.identity = options.identity;
  bus_options.allow_insecure = options.insecure;
  bus_options.discovery_server = options.discovery_server;
  if (bus_options.discovery_server.empty()) {
    if (const char* env = std::getenv(transport::kDiscoveryServerEnvironmentVariable)) bus_options.discovery_server = env;
  }
  return bus_options;
}

namespace {

template <typename BusType>
std::unique_ptr<BusType> OrRefuse(Result<std::unique_ptr<BusType>> bus, const std::string& program) {
  if (!bus) {
    std::cerr << program << ": refusing to start: " << ToString(bus.errors()) << '\n';
    return nullptr;
  }
  return std::move(bus).value();
}

}  // namespace

std::unique_ptr<transport::Bus> MakeBus(const DdsOptions& options, const std::string& participant_name,
                                        const std::string& program) {
  return OrRefuse(transport::CreateBus(ToBusOptions(options, participant_name)), program);
}

std::unique_ptr<transport::RawBus> MakeRawBus(const DdsOptions& options, const std::string& participant_name,
                                              const std::string& program) {
  return OrRefuse(transport::CreateRawBus(ToBusOptions(options, participant_name)), program);
}

void InstallStopHandlers() {
  struct sigaction action {};
  action.sa_handler = OnStopSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  if (const char* text = std::getenv(kLauncherPidVariable)) {
    char* end = nullptr;
    const long launcher = std::strtol(text, &end, 10);
    if (end != text && *end == '\0' && launcher > 1) {
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (getppid() != launcher) {
        // Started through a wrapper that did not exec (the signal follows the direct parent, so it
        // says nothing of the launcher), or the launcher died before the request was in place.
        prctl(PR_SET_PDEATHSIG, 0);
        if (kill(static_cast<pid_t>(launcher), 0) != 0 && errno == ESRCH) g_stop = true;
      }
    }
  }
}

bool StopRequested() noexcept { return g_stop.load(); }

bool AwaitLastAcknowledgments(const std::string& who, const std::vector<transport::WriterBase*>& writers, bool stopped,
                              const std::string& what) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(stopped ? 300 : 1000);
  bool all = true;
  for (transport::WriterBase* writer : writers) {
    const auto left = std::max(std::chrono::steady_clock::duration::zero(), until - std::chrono::steady_clock::now());
    all = writer->WaitForAcknowledgments(std::chrono::duration_cast<std::chrono::nanoseconds>(left)) && all;
  }
  if (!all) Log(who, "not every reader acknowledged " + what + " (a reader's process may be gone)");
  return all;
}

void Log(const std::string& who, const std::string& message) {
  static std::mutex mutex;
  timeval tv{};
  gettimeofday(&tv, nullptr);
  std::tm tm{};
  localtime_r(&tv.tv_sec, &tm);
  char stamp[32];
  std::snprintf(stamp, sizeof stamp, "%02d:%02d:%02d.%03d", tm.tm_hour, tm.tm_min, tm.tm_sec,
                static_cast<int>(tv.tv_usec / 1000));
  std::lock_guard<std::mutex> lock(mutex);
  std::cerr << stamp << " [" << who << "] " << message << std::endl;
}

std::string Seconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", t);
  return buf;
}

std::optional<ListenAddress> ParseListenAddress(const std::string& text, std::string& why) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0) {
    why = "expected HOST:PORT, e.g. 127.0.0.1:8080, got '" + text + "'";
    return std::nullopt;
  }
  ListenAddress a{text.substr(0, colon), 0};
  if (a.host.size() > 2 && a.host.front() == '[' && a.host.back() == ']') a.host = a.host.substr(1, a.host.size() - 2);
  const std::string port = text.substr(colon + 1);
  if (port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos || std::stoi(port) > 65535) {
    why = "the port of '" + text + "' is not a number from 0 to 65535";
    return std::nullopt;
  }
  a.port = std::stoi(port);
  return a;
}

}  // namespace vfleet::service
