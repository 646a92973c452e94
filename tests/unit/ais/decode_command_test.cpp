#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "services/ais/contacts_command.hpp"
#include "services/ais/decode_command.hpp"
#include "services/ais/input.hpp"

using namespace vfleet::ais_cli;

namespace {

// A temporary file removed at scope exit.
struct TempFile {
  explicit TempFile(const std::string& content) {
    char name[] = "/tmp/vfleet-ais-test-XXXXXX";
    const int fd = mkstemp(name);
    REQUIRE(fd >= 0);
    close(fd);
    path = name;
    std::ofstream(path, std::ios::binary) << content;
  }
  ~TempFile() { std::remove(path.c_str()); }
  std::string path;
};

const char* kLog =
    "!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A\n"
    "!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4B\n"
    "!AIVDM,2,1,1,A,55?MbV02;H;s<HtKR20EHE:0@T4@Dn2222222216L961O5Gf0NSQEp6ClRp8,0*1C\n"
    "!AIVDM,2,2,1,A,88888888880,2*25\n"
    "garbage\n"
    "!AIVDM,1,1,,A,402B4L1uubaN`1d:>REe@jA028Gh,0*6B\n";

}  // namespace

TEST_CASE("decode: JSON lines out, rejected lines and a summary on stderr, exit 0") {
  TempFile file(kLog);
  DecodeOptions options;
  options.input = file.path;
  std::ostringstream out, err;
  CHECK(RunDecode(options, out, err) == 0);
  std::istringstream lines(out.str());
  std::string line;
  std::vector<nlohmann::json> objects;
  while (std::getline(lines, line)) objects.push_back(nlohmann::json::parse(line));
  REQUIRE(objects.size() == 2);
  CHECK(objects[0]["type"] == 1);
  CHECK(objects[1]["type"] == 5);
  CHECK(objects[1]["shipname"] == "EVER DIADEM");
  const std::string e = err.str();
  CHECK(e.find("line 2: checksum: mismatch") != std::string::npos);
  CHECK(e.find("line 5: sentence: not an NMEA sentence") != std::string::npos);
  CHECK(e.find("6 lines, 2 messages decoded (2 printed), 1 of types not decoded here, 2 lines rejected") !=
        std::string::npos);
  CHECK(e.find("decoded by type: 1: 1, 5: 1") != std::string::npos);
  CHECK(e.find("skipped by type: 4: 1") != std::string::npos);
  CHECK(e.find("rejected lines by cause: checksum: 1, sentence: 1") != std::string::npos);
}

TEST_CASE("decode: --quiet keeps only the summary") {
  TempFile file(kLog);
  DecodeOptions options;
  options.input = file.path;
  options.quiet = true;
  std::ostringstream out, err;
  CHECK(RunDecode(options, out, err) == 0);
  CHECK(err.str().find("line 2:") == std::string::npos);
  CHECK(err.str().find("2 lines rejected") != std::string::npos);
}

TEST_CASE("decode: an unreadable input is exit 2 with the reason") {
  DecodeOptions options;
  options.input = "/nonexistent/vfleet.nmea";
  std::ostringstream out, err;
  CHECK(RunDecode(options, out, err) == 2);
  CHECK(err.str().find("/nonexistent/vfleet.nmea") != std::string::npos);
  CHECK(out.str().empty());
  options.input = "/tmp";
  CHECK(RunDecode(options, out, err) == 2);
  CHECK(err.str().find("is a directory") != std::string::npos);
}

TEST_CASE("decode: an empty file, a file without final newline, overlong lines") {
  TempFile empty("");
  DecodeOptions options;
  options.input = empty.path;
  std::ostringstream out, err;
  CHECK(RunDecode(options, out, err) == 0);
  CHECK(err.str().find("0 lines") != std::string::npos);

  TempFile tail("!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A\n" + std::string(100000, 'x'));
  options.input = tail.path;
  std::ostringstream out2, err2;
  CHECK(RunDecode(options, out2, err2) == 0);
  CHECK(err2.str().find("line 2: line: longer than 1024 characters") != std::string::npos);
  const std::string printed = out2.str();
  CHECK(std::count(printed.begin(), printed.end(), '\n') == 1);
}

TEST_CASE("decode: bytes that are not ASCII never reach the JSON (fuzzer finding)") {
  // Found by tests/fuzz: a 0xC9 byte in receiver metadata made the JSON serializer throw.
  TempFile file("!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A,b0036\xC9x,1272672016\n"
                "!AIVDM,1,1,,A,15RTgt0PAso;90TKcjM8h6g208CQ,0*4A,b0036,1272672016\n");
  DecodeOptions options;
  options.input = file.path;
  options.json.origin = true;
  std::ostringstream out, err;
  CHECK(RunDecode(options, out, err) == 0);
  CHECK(err.str().find("line 1: line: byte 0xC9 at column 54 is not printable ASCII") != std::string::npos);
  const auto j = nlohmann::json::parse(out.str());
  CHECK(j["origin"]["source"] == "0036");
  CHECK(j["origin"]["unix_time"] == 1272672016);
}

TEST_CASE("decode: a failing output is a runtime failure") {
  TempFile file(kLog);
  DecodeOptions options;
  options.input = file.path;
  std::ostringstream out, err;
  out.setstate(std::ios::badbit);
  CHECK(RunDecode(options, out, err) == 1);
}

TEST_CASE("Bounded line reading cuts long lines and keeps going") {
  std::istringstream in("abcdef\nxy\r\n\nlast");
  std::string line;
  REQUIRE(ReadBoundedLine(in, line, 3));
  CHECK(line == "abc");
  REQUIRE(ReadBoundedLine(in, line, 3));
  CHECK(line == "xy\r");
  REQUIRE(ReadBoundedLine(in, line, 3));
  CHECK(line.empty());
  REQUIRE(ReadBoundedLine(in, line, 3));
  CHECK(line == "las");
  CHECK_FALSE(ReadBoundedLine(in, line, 3));
}

TEST_CASE("contacts: the table comes out in the local frame") {
  TempFile file(kLog);
  ContactsOptions options;
  options.input = file.path;
  options.origin = {48.38, -123.39};
  std::ostringstream out, err;
  CHECK(RunContacts(options, out, err) == 0);
  std::istringstream lines(out.str());
  std::string line;
  std::vector<nlohmann::json> contacts;
  while (std::getline(lines, line)) contacts.push_back(nlohmann::json::parse(line));
  REQUIRE(contacts.size() == 2);
  const auto& ship = contacts[1];  // 371798000 after 351759000
  CHECK(ship["mmsi"] == 371798000);
  CHECK(ship["class"] == "A");
  CHECK(ship["stale"] == false);
  // 48.381633 N 123.395383 W is west and a little north of the origin.
  CHECK(ship["x_m"].get<double>() < -300);
  CHECK(ship["y_m"].get<double>() > 100);
  // Course 224 (compass) is -134 deg in the math frame.
  CHECK(std::abs(ship["course_deg"].get<double>() - (-134.0)) < 1e-9);
  CHECK(contacts[0]["name"] == "EVER DIADEM");
  CHECK(contacts[0]["x_m"].is_null());
  CHECK(contacts[0]["stale"] == true);
}
