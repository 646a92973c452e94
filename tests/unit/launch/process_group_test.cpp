// Starting and stopping a run's processes: exit statuses, logs, and what a child inherits.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>

#include "services/launch/process_group.hpp"

namespace vfleet::launch {
namespace {

std::string TempPath(const std::string& name) {
  return "/tmp/vfleet-process-group-" + std::to_string(::getpid()) + "-" + name;
}

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST_CASE("a child's output goes to its log and its exit status is reported", "[launch]") {
  ProcessGroup group;
  std::string error;
  const std::string log = TempPath("echo.log");
  REQUIRE(group.Start({"echo", {"/bin/sh", "-c", "echo hello; echo oops >&2; exit 3"}, log}, error));
  const auto ended = group.WaitFor("echo", std::chrono::seconds(10));
  REQUIRE(ended.has_value());
  CHECK(ended->code == 3);
  CHECK(Read(log) == "hello\noops\n");
  std::remove(log.c_str());
}

// Cyclone DDS opens its sockets without close-on-exec: a child must not hold the launcher's
// descriptors (its recorder's ports), or they stay bound as long as any child lives.
TEST_CASE("a child inherits none of the launcher's descriptors beyond stdio", "[launch]") {
  const int open_in_parent = ::open("/dev/null", O_RDONLY);  // no O_CLOEXEC, as Cyclone's sockets
  REQUIRE(open_in_parent > 2);
  ProcessGroup group;
  std::string error;
  const std::string log = TempPath("fds.log");
  const std::string probe = "test -e /proc/self/fd/" + std::to_string(open_in_parent) + " && echo inherited; exit 0";
  REQUIRE(group.Start({"probe", {"/bin/sh", "-c", probe}, log}, error));
  const auto ended = group.WaitFor("probe", std::chrono::seconds(10));
  ::close(open_in_parent);
  REQUIRE(ended.has_value());
  CHECK(ended->code == 0);
  CHECK(Read(log).empty());
  std::remove(log.c_str());
}

TEST_CASE("a program that does not exist is refused with the reason", "[launch]") {
  ProcessGroup group;
  std::string error;
  CHECK_FALSE(group.Start({"ghost", {"/nonexistent/vfleet-ghost"}, TempPath("ghost.log")}, error));
  CHECK_THAT(error, Catch::Matchers::Contains("cannot start /nonexistent/vfleet-ghost"));
  std::remove(TempPath("ghost.log").c_str());
}

}  // namespace
}  // namespace vfleet::launch
