// vfleet-view: a fleet's live chart in a web page. Joins a fleet's DDS domain as a read-only
// participant (it publishes nothing; in a secure fleet it holds the `observer` role), or plays a
// recorded run again, and serves the page and its JSON API over HTTP on 127.0.0.1 unless told
// otherwise.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <thread>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "common/scenario/scenario.hpp"
#include "services/common/service_support.hpp"
#include "services/view/picture_sources.hpp"
#include "services/view/view_server.hpp"
#include "services/common/command_line.hpp"

#ifndef VFLEET_WEB_DIR
#define VFLEET_WEB_DIR "services/view/web"
#endif

namespace {

using namespace vfleet;
constexpr int kRefused = 2;
const std::string kWho = "vfleet-view";

bool Loopback(const std::string& host) { return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0; }

bool IsDirectory(const std::string& path) {
  std::ifstream probe(path + "/.");
  return static_cast<bool>(probe);
}

// The scenario a run folder's summary names, if it still loads.
std::optional<scenario::Scenario> ScenarioOfRun(const std::string& run_dir) {
  std::ifstream in(run_dir + "/summary.json");
  if (!in) return std::nullopt;
  const nlohmann::json summary = nlohmann::json::parse(in, nullptr, false);
  if (!summary.is_object() || !summary.contains("scenario_file") || !summary["scenario_file"].is_string()) return std::nullopt;
  const std::string file = summary["scenario_file"];
  auto s = scenario::LoadScenario(file);
  if (!s) {
    service::Log(kWho, "the run's scenario " + file + " does not load (drawn without its areas): " + ToString(s.errors()));
    return std::nullopt;
  }
  return *s;
}

// An installed program's page (bin/../share/vfleet/web), else the source tree's.
std::string DefaultWebDir() {
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n > 0) {
    std::string exe(self, static_cast<std::size_t>(n));
    const std::string installed = exe.substr(0, exe.rfind('/')) + "/../share/vfleet/web";
    if (std::ifstream(installed + "/index.html")) return installed;
  }
  return VFLEET_WEB_DIR;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vfleet-view: a fleet's live chart in a web page (boats, contacts, each boat's field), from a "
               "fleet's DDS domain or a recorded run. Read-only: it publishes nothing."};
  service::DdsOptions dds;
  service::AddDdsOptions(app, dds);
  std::string run;
  app.add_option("RUN", run, "A run folder (its run.mcap) or an .mcap file to play again; without it, the fleet live");
  std::string listen = "127.0.0.1:8080";
  app.add_option("--listen", listen, "Where to serve the page, HOST:PORT (default 127.0.0.1:8080; port 0: any free one)");
  std::string scenario_path;
  app.add_option("--scenario", scenario_path, "The fleet's scenario (origin, areas); a run folder's own by default");
  double speed = 1.0;
  app.add_option("--speed", speed, "Replay: simulated seconds per second (default 1; 0: as fast as it reads)")
      ->check(service::ZeroOrIn(scenario::kSlowestClock, scenario::kFastestClock));
  double rate_hz = 10;
  app.add_option("--rate", rate_hz, "Updates a second pushed to each page (default 10)")->check(service::FiniteIn(0.5, 50.0));
  std::string web_dir;
  app.add_option("--web-dir", web_dir,
                 "Folder of the page's files (default: ../share/vfleet/web beside the program if installed, "
                 "else the source tree's services/view/web)");
  std::string url_file;
  app.add_option("--url-file", url_file, "Write the page's URL to this file once it is served");
  if (const auto exit_status = vfleet::service::ParseCommandLine(app, argc, argv)) return *exit_status;

  if (web_dir.empty()) web_dir = DefaultWebDir();
  std::string why;
  const auto address = service::ParseListenAddress(listen, why);
  if (!address) {
    std::cerr << kWho << ": --listen: " << why << "\n";
    return kRefused;
  }

  std::optional<scenario::Scenario> scenario;
  if (!scenario_path.empty()) {
    auto s = scenario::LoadScenario(scenario_path);
    if (!s) {
      std::cerr << kWho << ": " << ToString(s.errors()) << "\n";
      return kRefused;
    }
    scenario = *s;
  }

  // Replay: the recording is read whole before anything is served, so that a bad file is said at once.
  std::optional<view::Recording> recording;
  if (!run.empty()) {
    const bool folder = IsDirectory(run);
    const std::string file = folder ? run + "/run.mcap" : run;
    Result<view::Recording> r = Error{file, "cannot be held in memory whole (too large for this machine)"};
    try {
      r = view::ReadRecording(file);
    } catch (const std::bad_alloc&) {
    }
    if (!r) {
      std::cerr << kWho << ": " << ToString(r.errors())
                << (folder ? "\n  (a run folder is replayed from its run.mcap: runs made with --no-record have none)" : "")
                << "\n";
      return kRefused;
    }
    if (!r->note.empty()) service::Log(kWho, r->note);
    if (!scenario && folder) scenario = ScenarioOfRun(run);
    recording = std::move(*r);
  }

  view::SharedPicture shared{{}, view::FleetPicture(recording ? "replay" : "live", scenario)};
  auto server = view::ViewServer::Create(shared, web_dir, std::chrono::milliseconds(static_cast<long>(1000 / rate_hz)));
  if (!server) {
    std::cerr << kWho << ": " << ToString(server.errors()) << "\n";
    return kRefused;
  }
  std::unique_ptr<transport::Bus> bus;
  if (!recording) {
    if (dds.identity.empty()) dds.identity = "observer";  // a secure fleet's read-only role
    bus = service::MakeBus(dds, "view", kWho);
    if (!bus) return kRefused;
  }
  auto port = (*server)->Bind(address->host, address->port);
  if (!port) {
    std::cerr << kWho << ": --listen: " << ToString(port.errors()) << "\n";
    return kRefused;
  }
  const std::string url = "http://" + (address->host.find(':') != std::string::npos ? "[" + address->host + "]" : address->host) +
                          ":" + std::to_string(*port) + "/";
  if (!Loopback(address->host)) {
    service::Log(kWho, "listening on " + address->host + ": anyone who reaches this host can watch the fleet "
                       "(the view has no login; it commands nothing)");
  }
  service::InstallStopHandlers();
  std::unique_ptr<view::PictureSource> source;
  if (recording) {
    source = view::StartReplaySource(std::move(*recording), speed, shared);
    service::Log(kWho, "replaying " + run + " at " + (speed > 0 ? std::to_string(speed) + "x" : "full speed"));
  } else {
    service::Log(kWho, "watching DDS domain " + std::to_string(dds.domain_id) + " (" + bus->transport_description() + ")");
    source = view::StartLiveSource(std::move(bus), shared);
  }
  (*server)->MarkRunning();
  std::thread serving([&] { (*server)->Run(); });
  service::Log(kWho, "serving " + url);
  if (!url_file.empty()) {
    // Whole or not at all: whoever waits for the file reads it as soon as it exists.
    const std::string partial = url_file + ".partial";
    std::ofstream(partial) << url << "\n";
    std::rename(partial.c_str(), url_file.c_str());
  }

  // A line every 30 s: where the run is and what the pages cost.
  auto last_report = std::chrono::steady_clock::now();
  std::uint64_t last_bytes = 0;
  while (!service::StopRequested()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const auto now = std::chrono::steady_clock::now();
    if (now - last_report < std::chrono::seconds(30)) continue;
    const double span_s = std::chrono::duration<double>(now - last_report).count();
    const std::uint64_t bytes = (*server)->streamed_bytes();
    nlohmann::json fleet;
    {
      std::lock_guard<std::mutex> lock(shared.mutex);
      fleet = shared.picture.Fleet(SystemClock().Now());
    }
    service::Log(kWho, "t=" + service::Seconds(fleet["t_s"].get<double>()) + " s: " + std::to_string(fleet["boats"].size()) +
                           " boats, " + std::to_string(fleet["contacts"].size()) + " contacts; " +
                           std::to_string(static_cast<long>((bytes - last_bytes) / span_s)) + " B/s to the pages");
    last_report = now;
    last_bytes = bytes;
  }
  source->Stop();
  (*server)->Stop();
  serving.join();
  service::Log(kWho, "stopped");
  return 0;
}
