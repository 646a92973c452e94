// vfleet-bench-ddsping: options, the pong process, and the measurement (ddsping.hpp).

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <stdexcept>
#include <thread>
#include <vector>

#include "common/transport/topics.hpp"
#include "tests/bench/dds/ddsping.hpp"

extern char** environ;

namespace vfleet::bench {
namespace {

using Clock = std::chrono::steady_clock;

std::string Usage() {
  return std::string("usage: vfleet-bench-ddsping [--rounds N] [--warmup N] [--domain ID] [--profile FILE] [--pong-thread]\n"
                     "Raw ") + kPingVendor +
         " ping-pong (VehicleState -> ActuatorCommand) between this process and a pong\n"
         "process it starts; prints round-trip p50/p90/p99 in microseconds.\n"
         "  --rounds N      measured round trips (default 20000)\n"
         "  --warmup N      round trips before measuring (default 1000)\n"
         "  --domain ID     DDS domain id (default 200 + pid % 30)\n"
         "  --profile FILE  " + kPingProfileHelp + ";\n"
         "                  it must pass the bus's loopback check\n"
         "  --pong-thread   the pong answers from its main thread instead of its listener\n";
}

// Throws std::invalid_argument on bad usage (exit 2).
PingOptions Parse(int argc, char** argv) {
  PingOptions o;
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

// Blocks until stdin closes: the ping closes it when done, or dies.
void WaitForStdinEof() {
  for (int c = std::getchar(); c != EOF; c = std::getchar()) {
  }
}

int Pong(const PingOptions& o) {
  std::unique_ptr<PingEndpoints> endpoints = MakePingEndpoints(o, false);
  if (!o.pong_thread) {
    endpoints->AnswerInListener(true);
    WaitForStdinEof();
    endpoints->AnswerInListener(false);
    return 0;
  }
  // A thread watches stdin so that the main thread can answer states until the ping is done.
  std::atomic<bool> done{false};
  std::thread eof([&] {
    WaitForStdinEof();
    done.store(true);
  });
  while (!done.load()) endpoints->AnswerNextState(std::chrono::milliseconds(50));
  eof.join();
  return 0;
}

// Starts this program again as the pong, its stdin a pipe whose closing ends it.
struct PongProcess {
  pid_t pid = -1;
  int stdin_fd = -1;

  explicit PongProcess(const PingOptions& o) {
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

int Ping(const PingOptions& o) {
  std::unique_ptr<PingEndpoints> endpoints = MakePingEndpoints(o, true);
  PongProcess pong(o);

  // Matching is asymmetric and a volatile sample sent before both sides know each other is
  // lost: re-send the first state until it is answered.
  const auto match_deadline = Clock::now() + std::chrono::seconds(20);
  for (;;) {
    if (Clock::now() > match_deadline) throw std::runtime_error("the pong never answered");
    if (!endpoints->Matched()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));  // matching has no event to wait on here
      continue;
    }
    Check(endpoints->WriteState(0, 0), "write");
    if (endpoints->WaitForCommand(0, std::chrono::milliseconds(200))) break;
  }

  std::vector<double> rtt_us;
  rtt_us.reserve(static_cast<std::size_t>(o.rounds));
  int lost = 0;
  const std::uint64_t total = static_cast<std::uint64_t>(o.warmup) + static_cast<std::uint64_t>(o.rounds);
  for (std::uint64_t step = 1; step <= total; ++step) {
    const auto sent = Clock::now();
    Check(endpoints->WriteState(step, static_cast<std::uint64_t>(sent.time_since_epoch().count())), "write");
    const bool answered = endpoints->WaitForCommand(step, std::chrono::seconds(1));
    const auto received = Clock::now();
    if (!answered) {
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
  std::printf("vfleet-bench-ddsping: raw %s round trip VehicleState -> ActuatorCommand, reliable KEEP_LAST %d\n",
              kPingVendor, transport::kVehicleStateTopic.qos.history_depth);
  std::printf("  transport: %s\n", endpoints->Description().c_str());
  std::printf("  domain %d, pong answers from its %s, %zu round trips after %d warm-up, %d lost\n", o.domain,
              o.pong_thread ? "main thread" : "listener", rtt_us.size(), o.warmup, lost);
  std::printf("  RTT us: p50 %.1f  p90 %.1f  p99 %.1f  max %.1f  mean %.1f\n", Percentile(rtt_us, 0.50),
              Percentile(rtt_us, 0.90), Percentile(rtt_us, 0.99), rtt_us.back(), mean);
  return lost == 0 && pong_status == 0 ? 0 : 1;
}

}  // namespace
}  // namespace vfleet::bench

int main(int argc, char** argv) {
  using namespace vfleet::bench;
  PingOptions options;
  try {
    for (int i = 1; i < argc; ++i) {
      if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
        std::fputs(Usage().c_str(), stdout);
        return 0;
      }
    }
    options = Parse(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vfleet-bench-ddsping: %s\n%s", e.what(), Usage().c_str());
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
