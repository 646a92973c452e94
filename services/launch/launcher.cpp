#include "services/launch/launcher.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <filesystem>
#include <thread>
#include <utility>

#include "common/core/number_text.hpp"
#include "common/msgs/names.hpp"
#include "common/security/keystore.hpp"
#include "common/security/roles.hpp"
#include "common/transport/bus.hpp"
#include "common/transport/discovery_server.hpp"
#include "common/transport/domain_claim.hpp"
#include "common/transport/topics.hpp"
#include "services/launch/checks.hpp"
#include "services/launch/process_group.hpp"
#include "services/launch/supervisor.hpp"
#include "services/launch/record.hpp"
#include "services/launch/recorder.hpp"
#include "services/launch/report.hpp"

namespace vfleet::launch {
namespace {

// "Fast DDS" or "Cyclone DDS", from the --dds-profile help (transport::ProfileOptionHelp), alone or
// within a program's --help, whose other options may name either vendor ("" if neither).
std::string VendorOf(const std::string& help) {
  if (help.find("Fast DDS XML configuration") != std::string::npos) return "Fast DDS";
  if (help.find("Cyclone DDS XML configuration") != std::string::npos) return "Cyclone DDS";
  return "";
}

// The DDS vendor a vfleet program was built on, from its --help ("" if it cannot be told).
std::string VendorOfProgram(const std::string& path) {
  std::string help;
  if (FILE* p = ::popen(("'" + path + "' --help 2>&1").c_str(), "r")) {
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) help.append(buf, n);
    ::pclose(p);
  }
  return VendorOf(help);
}

// The first --bin process whose program runs on a DDS vendor other than `mine`, with that
// vendor: {process, vendor}, or nullopt if every program runs on `mine` (or cannot be told).
std::optional<std::pair<std::string, std::string>> OtherVendorProcess(const std::map<std::string, std::string>& bins,
                                                                      const std::string& mine) {
  for (const auto& [process, path] : bins) {
    if (process == "discovery") continue;  // the discovery server is Fast DDS's own program
    const std::string theirs = VendorOfProgram(path);
    if (!theirs.empty() && theirs != mine) return std::make_pair(process, theirs);
  }
  return std::nullopt;
}

// A restarted boat's home is still its start: --home=X,Y, exact (%.17g), one argument so that a
// negative X is not taken for an option.
std::string HomeArgument(const Eigen::Vector2d& start) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "--home=%.17g,%.17g", start.x(), start.y());
  return buf;
}

std::string SelfDir() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return ".";
  std::string path(buf, static_cast<std::size_t>(n));
  return path.substr(0, path.find_last_of('/'));
}

// `program` as execvp would find it on $PATH, else "" (the launcher spawns by path).
std::string OnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/bin:/bin";
  for (std::size_t start = 0; start <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string candidate = (end > start ? dirs.substr(start, end - start) : ".") + "/" + program;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return "";
}

// --discovery-server (or $VFLEET_DISCOVERY_SERVER): its address, and the server program to run;
// false, having said why, if it cannot be: only Fast DDS has a discovery server, so every
// process of the fleet must run on Fast DDS.
bool CheckDiscoveryServer(LaunchOptions& o, std::ostream& out, std::optional<transport::DiscoveryServer>& server,
                          std::string& program) {
  if (o.dds.discovery_server.empty()) {
    if (const char* env = std::getenv(transport::kDiscoveryServerEnvironmentVariable)) o.dds.discovery_server = env;
  }
  if (o.dds.discovery_server.empty()) return true;
  auto parsed = transport::ParseDiscoveryServer(o.dds.discovery_server, "--discovery-server");
  if (!parsed) {
    out << "vfleet-launch: " << ToString(parsed.errors()) << "\n";
    return false;
  }
  const std::string mine = VendorOf(transport::ProfileOptionHelp());
  const char* cyclone_note = ": Cyclone DDS has no discovery server (its LAN profile discovers through fixed unicast "
                             "peers; docs/dds.md §8)\n";
  if (mine != "Fast DDS") {
    out << "vfleet-launch: --discovery-server needs a Fast DDS build, this one runs on " << mine << cyclone_note;
    return false;
  }
  if (const auto other = OtherVendorProcess(o.bins, mine)) {
    out << "vfleet-launch: --discovery-server needs every process on Fast DDS, but " << other->first << " ("
        << o.bins.at(other->first) << ") runs on " << other->second << cyclone_note;
    return false;
  }
  const auto given = o.bins.find("discovery");
  program = given != o.bins.end() ? given->second : OnPath("fast-discovery-server");
  if (program.empty()) {
    out << "vfleet-launch: --discovery-server: fast-discovery-server (Debian's fastdds-tools) is not on the PATH; "
           "install it or give --bin discovery=PATH\n";
    return false;
  }
  server = *parsed;
  return true;
}

bool MakeDirs(const std::string& path) {
  std::string partial;
  for (std::size_t i = 0; i <= path.size(); ++i) {
    if (i == path.size() || path[i] == '/') {
      if (!partial.empty() && mkdir(partial.c_str(), 0755) != 0 && errno != EEXIST) return false;
    }
    if (i < path.size()) partial += path[i];
  }
  return true;
}

// The executable of one of the run's processes: --bin's, else the program in --bin-dir.
std::string ProgramOf(const LaunchOptions& o, const std::string& process, const std::string& program) {
  auto it = o.bins.find(process);
  return it != o.bins.end() ? it->second : o.bin_dir + "/" + program;
}

// Every program the run starts, and every NMEA log the broadcaster reads, is there: one clear
// message now rather than a process that dies at the start of the run.
bool CheckInputsExist(const scenario::Scenario& s, const LaunchOptions& o, bool broadcaster, std::ostream& out) {
  std::vector<std::pair<std::string, std::string>> programs{{"physics", "vfleet-physics"}, {"shore", "vfleet-shore"}};
  if (broadcaster) programs.emplace_back("ais", "vfleet-ais");
  if (o.record) programs.emplace_back("record", "vfleet-record");
  if (!o.view.empty()) programs.emplace_back("view", "vfleet-view");
  for (const auto& b : s.boats) programs.emplace_back("boat-" + b.id, "vfleet-boat");
  bool ok = true;
  std::set<std::string> said;
  for (const auto& [process, program] : programs) {
    const std::string path = ProgramOf(o, process, program);
    std::error_code ec;
    if (said.count(path) || (std::filesystem::is_regular_file(path, ec) && access(path.c_str(), X_OK) == 0)) continue;
    said.insert(path);
    out << "vfleet-launch: " << process << ": no executable program at " << path
        << (o.bins.count(process) ? " (--bin)" : " (--bin-dir)") << "\n";
    ok = false;
  }
  if (broadcaster) {
    for (std::size_t i = 0; i < s.ais.files.size(); ++i) {
      const std::string& file = s.ais.files[i];
      std::error_code ec;
      const bool regular = std::filesystem::is_regular_file(file, ec);
      if (regular && access(file.c_str(), R_OK) == 0) continue;
      out << "vfleet-launch: " << s.path << ": ais.files[" << i << "]: " << file
          << (std::filesystem::exists(file, ec) ? (regular ? " cannot be read" : " is not a file") : " does not exist")
          << "\n";
      ok = false;
    }
  }
  return ok;
}

}  // namespace

bool RunsBroadcaster(const scenario::Scenario& s) {
  return !s.obstacles.empty() || !s.ais.files.empty() || s.ais.udp_port != 0;
}

bool CheckOptions(const scenario::Scenario& s, LaunchOptions& o, CheckedOptions& checked, std::ostream& out) {
  if (o.out_dir.empty()) o.out_dir = "out/" + s.name;
  if (o.bin_dir.empty()) o.bin_dir = SelfDir();
  if (!o.domain_given && s.domain_id) {
    o.dds.domain_id = *s.domain_id;
    o.domain_given = true;
  }
  for (const auto& [process, path] : o.bins) {
    const bool known = process == "physics" || process == "ais" || process == "shore" || process == "record" ||
                       process == "view" || process == "discovery" ||
                       std::any_of(s.boats.begin(), s.boats.end(),
                                   [&](const scenario::BoatConfig& b) { return process == "boat-" + b.id; });
    if (!known) {
      out << "vfleet-launch: --bin " << process << "=" << path << ": scenario '" << s.name
          << "' has no process of that name (physics, ais, shore, record, view, discovery, boat-ID)\n";
      return false;
    }
  }
  if (!CheckInputsExist(s, o, RunsBroadcaster(s), out)) return false;
  if (std::error_code ec; std::filesystem::exists(o.out_dir, ec) && !std::filesystem::is_directory(o.out_dir, ec)) {
    out << "vfleet-launch: --out " << o.out_dir << " is not a folder (the run folder is made there)\n";
    return false;
  }
  // A secure run: every process's identity checked before any starts, so that a bad keystore
  // is one clear message here rather than a process that dies in a restart loop.
  if (o.dds.security.empty()) {
    if (const char* env = std::getenv("VFLEET_SECURITY")) o.dds.security = env;
  }
  if (!o.dds.security.empty()) {
    o.dds.security = security::Keystore(o.dds.security).dir();  // children run elsewhere: absolute
    if (!std::filesystem::is_directory(o.dds.security)) {
      out << "vfleet-launch: no keystore at " << o.dds.security << " (vfleet-keys init " << o.dds.security
          << " --scenario " << s.path << " makes one)\n";
      return false;
    }
    std::vector<std::string> ids;
    for (const auto& b : s.boats) ids.push_back(b.id);
    Errors problems;
    for (const auto& role : security::FleetRoles(ids)) {
      auto identity = security::CheckIdentity(security::Keystore(o.dds.security), role, std::time(nullptr));
      if (!identity) problems.insert(problems.end(), identity.errors().begin(), identity.errors().end());
    }
    // Fast DDS 2.9 and Cyclone 0.10 complete a secure handshake only when the Cyclone side starts
    // it (docs/dds.md §3): a mixed secure fleet would stall, so it is refused.
    const std::string mine = VendorOf(transport::ProfileOptionHelp());
    if (const auto other = OtherVendorProcess(o.bins, mine)) {
      out << "vfleet-launch: " << other->first << " (" << o.bins.at(other->first) << ") runs on " << other->second
          << ", this build on " << mine
          << ": a secure fleet needs one DDS vendor (their secure handshake fails one way round; docs/dds.md "
             "§3). Take every process from one build, or run the mixed fleet without --security\n";
      return false;
    }
    if (!problems.empty()) {
      out << "vfleet-launch: the keystore cannot secure this fleet (vfleet-keys check " << o.dds.security
          << " explains more):\n" << ToString(problems) << "\n";
      return false;
    }
  }
  // A discovery server: this launcher runs it, and every process (here or on another host, given
  // the same --discovery-server) is its client.
  if (!CheckDiscoveryServer(o, out, checked.discovery_server, checked.discovery_program)) return false;
  // The profile every process of this build loads (each verifies it again as it starts), on the
  // domain given or the first a run may take.
  service::DdsOptions dds = o.dds;
  if (!o.domain_given) dds.domain_id = kFirstDefaultDomain;
  auto transport = transport::CheckTransport(service::ToBusOptions(dds, "launch"));
  if (!transport) {
    out << "vfleet-launch: " << ToString(transport.errors()) << "\n";
    return false;
  }
  checked.transport = *transport;
  return true;
}

int Launch(const scenario::Scenario& s, LaunchOptions o, std::ostream& out) {
  CheckedOptions checked;
  if (!CheckOptions(s, o, checked, out)) return 2;
  const std::optional<transport::DiscoveryServer>& discovery_server = checked.discovery_server;
  // Held until the run ends: another vfleet-launch of this host neither takes this domain by
  // default nor runs on it when told to.
  std::optional<transport::DomainClaim> claim;
  if (o.domain_given) {
    claim = transport::DomainClaim::Take(o.dds.domain_id);
    if (claim->outcome() == transport::DomainClaim::Outcome::kHeld) {
      out << "vfleet-launch: DDS domain " << o.dds.domain_id << " is in use by another vfleet-launch (or a vfleet "
          << "test) on this host; give another with --domain\n";
      return 2;
    }
  } else {
    // From a pid-dependent start, so that launches started at the same moment rarely try the same id.
    claim = transport::DomainClaim::FirstFree(kFirstDefaultDomain, kLastDefaultDomain,
                                              kFirstDefaultDomain + static_cast<int>(getpid() % 80));
    if (!claim) {
      out << "vfleet-launch: every DDS domain of " << kFirstDefaultDomain << ".." << kLastDefaultDomain
          << " is in use by another vfleet-launch on this host; give one with --domain\n";
      return 2;
    }
    o.dds.domain_id = claim->domain_id();
  }
  const std::string logs = o.out_dir + "/logs";
  if (!MakeDirs(logs)) {
    out << "vfleet-launch: cannot create " << logs << "\n";
    return 2;
  }
  const auto wall_start = std::chrono::steady_clock::now();
  auto bus = service::MakeBus(o.dds, "launch", "vfleet-launch");
  if (!bus) return 2;
  Recorder recorder(*bus, s.BoatIds());
  auto events_out = transport::MakeWriter(*bus, transport::EventTopicOf(transport::kLauncherSource));
  for (const auto& b : s.boats) recorder.Know(b.id);
  for (const auto& ob : s.obstacles) recorder.Know(ob.id);
  Record record;
  RunInfo info;
  info.domain_id = o.dds.domain_id;

  auto bin = [&](const std::string& process, const std::string& program) { return ProgramOf(o, process, program); };
  // A process taken from another build (--bin) may run on the other DDS backend: it gets the
  // domain but not this build's --dds-profile, and finds its own vendor's default (or its
  // environment variable: $VFLEET_DDS_PROFILE or $VFLEET_CYCLONEDDS_CONFIG).
  auto with_common = [&](const std::string& process, std::vector<std::string> argv) {
    argv.insert(argv.end(), {"--domain", std::to_string(o.dds.domain_id)});
    if (!o.dds.profile.empty() && o.bins.count(process) == 0) argv.insert(argv.end(), {"--dds-profile", o.dds.profile});
    if (o.dds.lan) argv.push_back("--lan");
    if (!o.dds.security.empty()) argv.insert(argv.end(), {"--security", o.dds.security});
    if (o.dds.insecure) argv.push_back("--insecure");
    if (discovery_server) argv.insert(argv.end(), {"--discovery-server", discovery_server->ToString()});
    return argv;
  };

  const bool broadcaster = RunsBroadcaster(s);
  std::vector<ProcessSpec> now;
  std::vector<std::pair<double, ProcessSpec>> later;
  if (discovery_server) {
    // First, so that the clients' first announcements find it (they retry every half second).
    const std::string profile = logs + "/discovery-server.xml";
    std::ofstream(profile) << transport::DiscoveryServerProfileXml(*discovery_server);
    now.push_back({"discovery", {checked.discovery_program, "-x", profile}, logs + "/discovery.log"});
  }
  const std::size_t late_boats = static_cast<std::size_t>(
      std::count_if(s.boats.begin(), s.boats.end(), [](const scenario::BoatConfig& b) { return b.start_delay_s > 0; }));
  // The recorder first: it says it is ready (a file) once it has matched every boat due now.
  const std::string ready_file = logs + "/record.ready";
  if (o.record) {
    std::remove(ready_file.c_str());
    // Every topic but the per-vehicle states, which repeat the fleet states' content: recording
    // them would make physics send each boat's state twice a step, a fifth more lock-step time.
    std::string topics;
    transport::ForEachTopic([&](const auto& t) {
      if (t.name == transport::kVehicleStateTopic.name || topics.find(std::string(t.name) + ",") != std::string::npos) return;
      topics += std::string(t.name) + ",";
    });
    topics.pop_back();
    now.push_back({"record",
                   with_common("record", {bin("record", "vfleet-record"), "-o", o.out_dir + "/run.mcap", "--progress-every",
                                          "0", "--ready-file", ready_file, "--ready-boats",
                                          std::to_string(s.boats.size() - late_boats), "--topics", topics}),
                   logs + "/record.log"});
  }
  // The live chart: a read-only participant like the recorder, not waited for by anyone.
  const std::string view_url_file = logs + "/view.url";
  if (!o.view.empty()) {
    std::remove(view_url_file.c_str());
    now.push_back({"view",
                   with_common("view", {bin("view", "vfleet-view"), "--listen", o.view, "--scenario", s.path,
                                        "--url-file", view_url_file}),
                   logs + "/view.log"});
  }
  if (broadcaster) now.push_back({"ais", with_common("ais", {bin("ais", "vfleet-ais"), "broadcast", s.path}), logs + "/ais.log"});
  for (const auto& b : s.boats) {
    std::vector<std::string> boat{bin("boat-" + b.id, "vfleet-boat"), "--id", b.id, "--kind",
                                  std::string(vehicle::KindName(b.kind)), HomeArgument(b.start)};
    if (!b.share_intent) boat.push_back("--no-intent");
    if (broadcaster && s.ais.range_m > 0) boat.insert(boat.end(), {"--contact-range", ExactNumber(s.ais.range_m)});
    ProcessSpec p{"boat-" + b.id, with_common("boat-" + b.id, std::move(boat)), logs + "/boat-" + b.id + ".log"};
    if (b.start_delay_s > 0) later.emplace_back(b.start_delay_s, p); else now.push_back(p);
  }
  now.push_back({"shore",
                 with_common("shore", {bin("shore", "vfleet-shore"), "run", s.path, "--ack-timeout",
                                       service::Seconds(o.start_timeout_s)}),
                 logs + "/shore.log"});
  std::vector<std::string> physics_argv = with_common("physics", {bin("physics", "vfleet-physics"), s.path});
  if (broadcaster) physics_argv.push_back("--expect-contacts");
  if (o.duration_s) physics_argv.insert(physics_argv.end(), {"--duration", std::to_string(*o.duration_s)});
  if (!o.clock.empty()) physics_argv.insert(physics_argv.end(), {"--clock", o.clock});
  physics_argv.insert(physics_argv.end(), {"--start-timeout", service::Seconds(o.start_timeout_s)});
  // Readers of the states at the start: the boats due now, the broadcaster, the launcher's recorder
  // and vfleet-record.
  const std::size_t state_readers = s.boats.size() - later.size() + (broadcaster ? 1 : 0) + 1 + (o.record ? 1 : 0);
  physics_argv.insert(physics_argv.end(), {"--expect-readers", std::to_string(state_readers)});
  now.push_back({"physics", physics_argv, logs + "/physics.log"});

  out << "vfleet-launch: scenario '" << s.name << "' (" << s.boats.size()
      << (s.boats.size() == 1 ? " boat, " : " boats, ") << s.obstacles.size()
      << (s.obstacles.size() == 1 ? " obstacle" : " obstacles") << "), DDS domain " << o.dds.domain_id << ", "
      << bus->transport_description() << "\n"
      << "  run folder " << o.out_dir << "\n";
  for (const auto& overlap : scenario::StartOverlaps(s)) {
    out << "  [WARN] " << scenario::StartOverlapText(overlap) << "\n";
  }
  Supervisor supervisor;
  // A restarted recorder would start run.mcap anew: it is not restarted, and a recording cut short
  // still yields every chunk it closed (vfleet-record info says where it ends).
  scenario::RestartPolicy never;
  never.restart = scenario::Restart::kNever;
  auto policy = [&](const std::string& process) { return process == "record" ? never : o.supervision.For(process); };
  auto start = [&](const ProcessSpec& p) {
    std::string error;
    if (!supervisor.Start(p, policy(p.name), error)) {
      out << "vfleet-launch: " << error << "\n";
      return false;
    }
    if (!o.quiet) out << "  started " << p.name << " (log " << p.log_path << ")\n";
    return true;
  };
  // A death or a restart: on the progress output, in the record, and on the bus for whoever
  // watches the fleet.
  auto report = [&](msgs::EventKind kind, const Fault& f, const std::string& what) {
    char t[32];
    std::snprintf(t, sizeof t, "t=%.1f s", record.last_t_s);
    out << "vfleet-launch: " << t << " " << f.process << " " << what << "\n";
    msgs::Event e;
    e.stamp_ns = static_cast<std::uint64_t>(std::llround(record.last_t_s * 1e9));
    e.kind = kind;
    e.source = transport::kLauncherSource;
    e.subject = f.process.substr(0, msgs::kMaxNameLength);
    e.other = f.Cause().substr(0, msgs::kMaxNameLength);
    e.detail = what.substr(0, msgs::kMaxTextLength);
    record.events.push_back(e);
    (void)events_out->Write(e);
  };

  // Services exit 0 only once the clock says the run is over (or on SIGTERM); anything else is
  // a fault, restarted as its policy says while the run goes on. Also polled while the run
  // starts, so that a process that dies then is seen at once, not when a wait for it times out.
  std::string refused;  // the first process that refused its input: the run stops
  auto poll_processes = [&] {
    const Supervisor::Changes changes = supervisor.Poll(record.last_t_s);
    for (std::size_t i : changes.died) {
      const Fault& f = supervisor.faults()[i];
      const scenario::RestartPolicy& p = policy(f.process);
      const std::string where = "; see " + logs + "/" + f.process + ".log";
      if (!f.gave_up) {
        report(msgs::EventKind::kProcessFault, f, "died (" + f.Cause() + "), restarting" + where);
      } else if (p.restart == scenario::Restart::kNever) {
        report(msgs::EventKind::kProcessFault, f, "died (" + f.Cause() + "), not restarted (restart: never)" + where);
      } else if (f.exit_code == kRefusedInputExit) {
        report(msgs::EventKind::kProcessFault, f, "died (" + f.Cause() + "), not restarted: it would refuse again" + where);
      } else {
        report(msgs::EventKind::kProcessFault, f, "died (" + f.Cause() + "), not restarted: " +
                                                      std::to_string(p.max_restarts) + " restarts used" + where);
      }
      // Its input or set-up is wrong, so the run would not be the one asked for: it is stopped
      // (the live view only watches: without it the run is the same).
      if (f.exit_code == kRefusedInputExit && f.process != "view" && refused.empty()) {
        refused = f.process;
        info.problems.push_back(f.process + " refused its input or set-up (exit status 2), so the run was stopped" +
                                where);
      }
    }
    for (std::size_t i : changes.restarted) report(msgs::EventKind::kProcessRestarted, supervisor.faults()[i], "restarted");
    for (const auto& error : changes.errors) {
      info.problems.push_back(error);
      out << "vfleet-launch: " << error << "\n";
    }
  };

  for (std::size_t i = 0; i + 1 < now.size(); ++i) {
    if (!start(now[i])) return 1;
  }
  // The recorder must hear the run from its first step: physics starts only once the recorder
  // has matched the boats' writers, and then waits itself until its states have every reader.
  const int boats_now = static_cast<int>(s.boats.size() - later.size());
  const auto discovery_deadline =
      std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                             std::chrono::duration<double>(o.start_timeout_s));
  const auto heard_everyone = [&] {
    return recorder.matched_boats() >= boats_now && (!broadcaster || recorder.matched_broadcasters() >= 1) &&
           (!o.record || !supervisor.Running("record") || std::ifstream(ready_file).good());
  };
  while (!heard_everyone() && std::chrono::steady_clock::now() < discovery_deadline && !service::StopRequested() &&
         refused.empty()) {
    recorder.Wait(std::chrono::milliseconds(50));
    recorder.Take(record, nullptr);
    poll_processes();
  }
  if (!heard_everyone() && refused.empty()) {
    out << "vfleet-launch: not every boat and broadcaster was discovered within " << service::Seconds(o.start_timeout_s)
        << " s (--start-timeout); starting anyway\n";
  }
  if (!o.view.empty() && refused.empty()) {
    // By now the view has long been serving (or has said why not, in its log).
    std::string url;
    const auto view_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!(std::ifstream(view_url_file) >> url) && supervisor.Running("view") &&
           std::chrono::steady_clock::now() < view_deadline) {
      recorder.Wait(std::chrono::milliseconds(50));
      recorder.Take(record, nullptr);
      poll_processes();
    }
    if (url.empty()) out << "vfleet-launch: the live view did not start; see " << logs << "/view.log\n";
    else out << "  live view: " << url << (o.record ? "  (vfleet-view " + o.out_dir + " replays the run after)" : "") << "\n";
  }
  if (refused.empty() && !start(now.back())) return 1;
  out.flush();

  auto last_progress = std::chrono::steady_clock::now();
  bool interrupted = !refused.empty();
  while (!record.finished && !interrupted) {
    recorder.Wait(std::chrono::milliseconds(100));
    recorder.Take(record, &out);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    for (auto it = later.begin(); it != later.end();) {
      if (wall < it->first) {
        ++it;
        continue;
      }
      std::string error;
      if (!supervisor.Start(it->second, policy(it->second.name), error)) info.problems.push_back(error);
      else if (!o.quiet) out << "  started " << it->second.name << " late, at " << it->first << " s (wall)\n";
      it = later.erase(it);
    }
    poll_processes();
    if (!refused.empty()) {
      interrupted = true;
      break;
    }
    // Without physics nothing moves: the run cannot end once it is gone for good.
    if (supervisor.GaveUp("physics") || (!supervisor.Running("physics") && !supervisor.Restarting("physics"))) {
      recorder.Wait(std::chrono::milliseconds(200));
      recorder.Take(record, &out);
      if (!record.finished) {
        info.problems.push_back("vfleet-physics ended without finishing the run and is not restarted; see " + logs +
                                "/physics.log");
        break;
      }
    }
    if (service::StopRequested()) {
      interrupted = true;
      info.problems.push_back("interrupted (Ctrl-C)");
      break;
    }
    if (!o.quiet && std::chrono::steady_clock::now() - last_progress >= std::chrono::duration<double>(o.progress_every_s)) {
      last_progress = std::chrono::steady_clock::now();
      const double duration = o.duration_s.value_or(s.clock.duration_s);
      char head[96];
      std::snprintf(head, sizeof head, "  t=%6.1f/%.0f s (%3.0f%%, %.1fx real time) ", record.last_t_s, duration,
                    100 * record.last_t_s / duration, wall > 0 ? record.last_t_s / wall : 0.0);
      out << head;
      for (const auto& [id, st] : record.status) out << " " << id << ":" << (st.phase.empty() ? std::string(msgs::ModeName(st.mode)) : st.phase);
      for (const auto& f : supervisor.faults()) {
        if (!f.restarted_at_t_s && !f.gave_up) out << " [" << f.process << " restarting]";
      }
      out << std::endl;
    }
  }
  // Let the last samples arrive, then stop everyone (physics has already ended on success).
  if (!interrupted) supervisor.WaitFor("physics", std::chrono::milliseconds(5000));
  // Physics ends only once its last samples are acknowledged, but the last state may still be on
  // its way through this process's middleware: it is waited for a little longer than the rest.
  const auto settled = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  const auto has_last_state = [&] {
    return !record.finished || (record.last_state_step && *record.last_state_step + 1 >= record.finished_step);
  };
  for (int i = 0; i < 3 || (!has_last_state() && std::chrono::steady_clock::now() < settled); ++i) {
    recorder.Wait(std::chrono::milliseconds(100));
    recorder.Take(record, nullptr);
  }
  if (record.finished && !has_last_state() && record.last_state_step) {
    record.missed_state_steps.emplace_back(*record.last_state_step + 1, record.finished_step - 1);
  }
  // A boat that never reported was never part of the run: the others passing says nothing of it.
  for (const auto& [delay_s, p] : later) {
    if (interrupted) break;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    info.problems.push_back(p.name + " was never started: the run ended after " +
                            ShortNumber(std::round(wall * 10) / 10) + " s of wall time, before its start_delay_s of " +
                            ShortNumber(delay_s) +
                            " s (a delay counts wall time, which a lock-step or scaled run outpaces)");
  }
  for (const auto& b : s.boats) {
    const bool started = std::none_of(later.begin(), later.end(), [&](const auto& l) { return l.second.name == "boat-" + b.id; });
    if (started && record.status.count(b.id) == 0 && !interrupted) {
      info.problems.push_back("boat " + b.id + " never reported a status: its process did not join the fleet; see " +
                              logs + "/boat-" + b.id + ".log");
    }
  }
  // The recorder last, so that it hears everything the others send until they end.
  for (const auto& ended : supervisor.StopAll(std::chrono::milliseconds(5000), "record")) {
    if (ended.code != 0 && ended.code != -15 && ended.name != "physics") {
      info.problems.push_back(ended.Describe() + " at shutdown; see its log");
    }
  }
  info.faults = supervisor.faults();
  info.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  for (const auto& p : supervisor.reaped()) info.processes.push_back({p.name, p.code, p.cpu_s, p.max_rss_kb});

  const std::vector<CheckResult> checks = EvaluateChecks(s, record);
  WriteCsvAndEvents(record, o.out_dir);
  WriteSummary(s, record, checks, info, o.out_dir + "/summary.json");
  std::string plot_error;
  const bool plotted = WriteTrackPlot(s, record, o.out_dir + "/tracks.png", plot_error);
  bool passed = info.problems.empty();
  out << "vfleet-launch: " << record.last_t_s << " s simulated in " << info.wall_s << " s wall\n";
  for (const auto& c : checks) {
    out << "  [" << (c.passed ? "PASS" : "FAIL") << "] " << c.name << ": " << c.detail << "\n";
    passed = passed && c.passed;
  }
  for (const auto& p : info.problems) out << "  [FAIL] " << p << "\n";
  if (const std::uint64_t forged = recorder.foreign_samples()) {
    out << "  [WARN] " << forged << " status(es) or event(s) naming another writer than their partition's were dropped "
        << "(a fault or a forgery; the first five of each are logged above)\n";
  }
  if (!record.missed_state_steps.empty()) {
    std::uint64_t missed = 0;
    std::string which;
    for (const auto& [first, last] : record.missed_state_steps) {
      missed += last - first + 1;
      if (which.size() >= 80) continue;  // the count says the rest
      which += (which.empty() ? "" : ", ") + std::to_string(first) + (last > first ? "-" + std::to_string(last) : "");
    }
    out << "  [WARN] the launcher's record misses " << missed << " fleet state(s), of step(s) " << which
        << ": states.csv and the checks lack them" << (o.record ? " (run.mcap has what vfleet-record heard)" : "") << "\n";
  }
  const bool record_died = std::any_of(info.faults.begin(), info.faults.end(), [](const Fault& f) { return f.process == "record"; });
  out << "  " << o.out_dir << "/summary.json, states.csv, contacts.csv, events.jsonl"
      << (plotted ? ", tracks.png" : " (plot failed: " + plot_error + ")")
      << (!o.record ? "" : record_died ? ", run.mcap (cut short: vfleet-record died, see logs/record.log)" : ", run.mcap")
      << "\n";
  out << (passed ? "PASSED" : "FAILED") << "\n";
  return passed ? 0 : !refused.empty() ? kRefusedInputExit : 1;  // a refused input is invalid input
}

}  // namespace vfleet::launch
