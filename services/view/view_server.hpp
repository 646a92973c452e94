#pragma once
// vfleet-view's HTTP side (cpp-httplib): the page and its assets, all served from memory (read
// at start from the web folder: no CDN, nothing from the internet), the JSON API, and the live
// stream as Server-Sent Events (the fleet's JSON about ten times a second, new events as they
// come). docs/view.md lists the API.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "common/core/result.hpp"
#include "services/view/picture_sources.hpp"

namespace httplib {
class Server;
}

namespace vfleet::view {

class ViewServer {
 public:
  // The page's files from `web_dir` (index.html, view.js, view.css, and d3 as installed by npm
  // in its node_modules); an error names what is missing and how to install it.
  static Result<std::unique_ptr<ViewServer>> Create(SharedPicture& shared, const std::string& web_dir,
                                                    std::chrono::milliseconds stream_period);
  ~ViewServer();

  // Binds host:port (port 0: any free one); returns the port bound.
  Result<int> Bind(const std::string& host, int port);
  // Serves until Stop (from another thread).
  void Run();
  // Ends the streams and the server, and waits until Run has returned (when it was called: call
  // MarkRunning first on the thread that will call Run).
  void Stop();
  void MarkRunning() { running_ = true; }

  static constexpr int kMaxStreams = 8;

  // Bytes sent on the streams so far (for the figures in the log).
  std::uint64_t streamed_bytes() const noexcept { return streamed_bytes_; }

 private:
  ViewServer(SharedPicture& shared, std::map<std::string, std::pair<std::string, std::string>> assets,
             std::chrono::milliseconds stream_period);
  void Routes();
  // The stream's `fleet` frame, rendered at most once a half period whatever the number of pages.
  std::string FleetFrame();

  SharedPicture& shared_;
  std::map<std::string, std::pair<std::string, std::string>> assets_;  // path -> (type, body)
  std::chrono::milliseconds stream_period_;
  std::unique_ptr<httplib::Server> server_;
  std::atomic<bool> stopping_{false};
  std::atomic<bool> running_{false};
  bool ran_out_ = false;  // Run has returned (under stop_mutex_)
  std::mutex stop_mutex_;
  std::condition_variable stop_wake_;
  std::atomic<int> streams_{0};
  std::atomic<std::uint64_t> streamed_bytes_{0};
  std::mutex frame_mutex_;
  std::string frame_;
  std::chrono::steady_clock::time_point frame_built_{};
};

}  // namespace vfleet::view
