#include "services/view/view_server.hpp"

#include <httplib.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

#include "common/core/decimal.hpp"
#include "services/common/service_support.hpp"

namespace vfleet::view {
namespace {

using nlohmann::json;

std::optional<std::string> ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Text from the wire or a recording need not be UTF-8: it is shown with U+FFFD, never thrown on.
std::string Dump(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

void Json(httplib::Response& res, const json& j, int status = 200) {
  res.status = status;
  res.set_header("Cache-Control", "no-store");
  res.set_content(Dump(j), "application/json");
}

void JsonError(httplib::Response& res, int status, const std::string& message) { Json(res, {{"error", message}}, status); }

// A query parameter as a number; nullopt (and a 400 answer) when it is not one.
std::optional<double> Number(const httplib::Request& req, httplib::Response& res, const char* name, double fallback) {
  if (!req.has_param(name)) return fallback;
  const std::string text = req.get_param_value(name);
  if (const std::optional<double> v = ParseDecimal(text)) return v;
  JsonError(res, 400, std::string("parameter '") + name + "' is not a number: '" + text + "'");
  return std::nullopt;
}

std::string SseFrame(const char* event, const std::string& data) {
  return std::string("event: ") + event + "\ndata: " + data + "\n\n";
}

}  // namespace

Result<std::unique_ptr<ViewServer>> ViewServer::Create(SharedPicture& shared, const std::string& web_dir,
                                                       std::chrono::milliseconds stream_period) {
  struct Asset {
    const char* url;
    std::string file;
    const char* type;
  };
  const Asset wanted[] = {
      {"/", web_dir + "/index.html", "text/html; charset=utf-8"},
      {"/view.js", web_dir + "/view.js", "text/javascript; charset=utf-8"},
      {"/view.css", web_dir + "/view.css", "text/css; charset=utf-8"},
      {"/vendor/d3.min.js", web_dir + "/node_modules/d3/dist/d3.min.js", "text/javascript; charset=utf-8"},
  };
  std::map<std::string, std::pair<std::string, std::string>> assets;
  Errors missing;
  for (const Asset& a : wanted) {
    auto body = ReadFile(a.file);
    if (!body) {
      missing.push_back({a.file, "cannot be read (the page's files; d3 comes from `npm ci` in " + web_dir +
                                     ", which deploy/setup.sh runs)"});
      continue;
    }
    assets[a.url] = {a.type, std::move(*body)};
  }
  if (!missing.empty()) return missing;
  return std::unique_ptr<ViewServer>(new ViewServer(shared, std::move(assets), stream_period));
}

ViewServer::ViewServer(SharedPicture& shared, std::map<std::string, std::pair<std::string, std::string>> assets,
                       std::chrono::milliseconds stream_period)
    : shared_(shared), assets_(std::move(assets)), stream_period_(stream_period), server_(std::make_unique<httplib::Server>()) {
  // Every open page holds a thread for its stream: room for a few pages and the API besides.
  server_->new_task_queue = [] { return new httplib::ThreadPool(kMaxStreams + 8); };
  // An idle page's connection lets its thread go soon, and a shutdown does not wait on it long.
  server_->set_keep_alive_timeout(1);
  server_->set_read_timeout(5, 0);
  server_->set_write_timeout(5, 0);
  Routes();
}

ViewServer::~ViewServer() { Stop(); }

void ViewServer::Routes() {
  for (const auto& [url, asset] : assets_) {
    const auto* a = &asset;
    server_->Get(url, [a](const httplib::Request&, httplib::Response& res) { res.set_content(a->second, a->first.c_str()); });
  }
  server_->Get("/api/scenario", [this](const httplib::Request&, httplib::Response& res) {
    std::lock_guard<std::mutex> lock(shared_.mutex);
    Json(res, shared_.picture.Scenario());
  });
  server_->Get("/api/fleet", [this](const httplib::Request&, httplib::Response& res) {
    std::lock_guard<std::mutex> lock(shared_.mutex);
    Json(res, shared_.picture.Fleet(SystemClock().Now()));
  });
  server_->Get("/api/events", [this](const httplib::Request& req, httplib::Response& res) {
    const auto since = Number(req, res, "since", 0);
    if (!since) return;
    std::lock_guard<std::mutex> lock(shared_.mutex);
    Json(res, shared_.picture.Events(static_cast<std::uint64_t>(std::clamp(*since, 0.0, 1e18))));
  });
  server_->Get("/api/mission", [this](const httplib::Request& req, httplib::Response& res) {
    std::lock_guard<std::mutex> lock(shared_.mutex);
    auto m = shared_.picture.Mission(req.get_param_value("boat"));
    if (m) Json(res, *m); else JsonError(res, 404, ToString(m.errors()));
  });
  server_->Get("/api/field", [this](const httplib::Request& req, httplib::Response& res) {
    const auto extent = Number(req, res, "extent", 200);
    if (!extent) return;
    const auto grid = Number(req, res, "grid", 21);
    if (!grid) return;
    if (!(*extent > 0 && *extent <= 1e6)) return JsonError(res, 400, "extent must be in (0, 1e6] metres");
    if (!(*grid >= 2 && *grid <= 101 && std::floor(*grid) == *grid)) return JsonError(res, 400, "grid must be a whole 2 to 101");
    Result<FieldInputs> in = Error{"boat", "not looked up"};
    {
      std::lock_guard<std::mutex> lock(shared_.mutex);
      in = shared_.picture.FieldInputsOf(req.get_param_value("boat"));
    }
    if (!in) return JsonError(res, 404, ToString(in.errors()));
    // Outside the lock: a large grid must not hold up the DDS pump or the streams.
    auto f = SampleField(*in, *extent, static_cast<int>(*grid));
    if (f) Json(res, *f); else JsonError(res, 404, ToString(f.errors()));
  });
  server_->Get("/api/stream", [this](const httplib::Request&, httplib::Response& res) {
    // Each open stream holds one of the server's threads: a bounded number, the rest refused.
    if (streams_.fetch_add(1) >= kMaxStreams) {
      streams_.fetch_sub(1);
      return JsonError(res, 503, "already " + std::to_string(kMaxStreams) + " pages streaming from this view");
    }
    res.set_header("Cache-Control", "no-store");
    auto sent_events = std::make_shared<std::uint64_t>(0);
    auto next_frame = std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, sent_events, next_frame](std::size_t, httplib::DataSink& sink) {
          try {
            std::string frames = FleetFrame();
            {
              std::lock_guard<std::mutex> lock(shared_.mutex);
              FleetPicture& p = shared_.picture;
              if (p.events_total() > *sent_events) {
                json events = p.Events(*sent_events);
                *sent_events = events["next"].get<std::uint64_t>();
                frames += SseFrame("events", Dump(events["events"]));
              }
            }
            if (!sink.write(frames.data(), frames.size())) return false;
            streamed_bytes_ += frames.size();
          } catch (const std::exception& e) {
            service::Log("vfleet-view", std::string("a stream ended: ") + e.what());
            return false;
          }
          // One frame a period, on a fixed beat (a slow write does not slow the beat down; a
          // stalled page skips the beats it missed).
          *next_frame = std::max(*next_frame + stream_period_, std::chrono::steady_clock::now() - stream_period_);
          std::unique_lock<std::mutex> lock(stop_mutex_);
          stop_wake_.wait_until(lock, *next_frame, [this] { return stopping_.load(); });
          return !stopping_;
        },
        [this](bool) { streams_.fetch_sub(1); });
  });
}

std::string ViewServer::FleetFrame() {
  // Every page's stream shares one rendering of the fleet per half period.
  std::lock_guard<std::mutex> cache_lock(frame_mutex_);
  const auto now = std::chrono::steady_clock::now();
  if (frame_.empty() || now - frame_built_ >= stream_period_ / 2) {
    json fleet;
    {
      std::lock_guard<std::mutex> lock(shared_.mutex);
      fleet = shared_.picture.Fleet(SystemClock().Now());
    }
    frame_ = SseFrame("fleet", Dump(fleet));
    frame_built_ = now;
  }
  return frame_;
}

Result<int> ViewServer::Bind(const std::string& host, int port) {
  const int bound = port == 0 ? server_->bind_to_any_port(host.c_str()) : (server_->bind_to_port(host.c_str(), port) ? port : -1);
  if (bound <= 0) return Error{host + ":" + std::to_string(port), "cannot listen there (in use, or not an address of this host)"};
  return bound;
}

void ViewServer::Run() {
  if (!stopping_) server_->listen_after_bind();
  std::lock_guard<std::mutex> lock(stop_mutex_);
  ran_out_ = true;
  stop_wake_.notify_all();
}

void ViewServer::Stop() {
  std::unique_lock<std::mutex> lock(stop_mutex_);
  stopping_ = true;
  stop_wake_.notify_all();  // the streams' waits
  // httplib's stop() does nothing before its listen loop has begun: ask until Run has returned
  // (or never began).
  while (running_ && !ran_out_) {
    lock.unlock();
    server_->stop();
    lock.lock();
    stop_wake_.wait_for(lock, std::chrono::milliseconds(10), [this] { return ran_out_; });
  }
}

}  // namespace vfleet::view
