// vfleet-ais: AIS input for the fleet. Decodes NMEA 0183 AIVDM/AIVDO feeds (files or standard
// input), and broadcasts a scenario's contacts over DDS (`broadcast`).
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "common/transport/bus.hpp"
#include "services/ais/contacts_command.hpp"
#include "services/ais/decode_command.hpp"
#include "services/ais/simulate_command.hpp"
#include "common/scenario/scenario.hpp"
#include "services/ais_broadcast/broadcast_command.hpp"
#include "services/common/command_line.hpp"

namespace {

void AddReassemblyOptions(CLI::App* cmd, double& timeout_s, vfleet::ais::ReassemblyLimits& limits) {
  cmd->add_option("--fragment-timeout", timeout_s,
                  "Seconds a multi-sentence message may take to complete (default 10)")
      ->check(vfleet::service::Positive());
  cmd->add_option("--fragment-window", limits.max_sentences_between,
                  "Other sentences tolerated between two fragments of one message (default 40)")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--max-pending", limits.max_pending,
                  "Incomplete multi-sentence messages held at once (default 32)")
      ->check(CLI::Range(1, 10000));
}

std::uint64_t SecondsToNs(double s) { return static_cast<std::uint64_t>(s * 1e9); }

// "lat,lon" in degrees; CLI11's own list options would also swallow the FILE that follows.
bool ParseLatLon(const std::string& text, vfleet::GeoPoint& out) {
  double lat = 0, lon = 0;
  char comma = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%lf %c %lf %c", &lat, &comma, &lon, &extra) != 3 || comma != ',') return false;
  if (!(lat >= -90.0 && lat <= 90.0 && lon >= -180.0 && lon <= 180.0)) return false;
  out = {lat, lon};
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "vfleet-ais: decode NMEA 0183 AIS sentences (!--VDM/!--VDO, types 1-3, 5, 18, 19, 21, 24, 27).\n"
      "Exit codes: 0 success (also when lines were rejected), 1 runtime failure, 2 bad usage or "
      "unreadable input."};
  app.require_subcommand(1);

  vfleet::ais_cli::DecodeOptions decode;
  double decode_timeout_s = 10.0;
  bool split24 = false;
  auto* decode_cmd = app.add_subcommand(
      "decode", "Decode an NMEA log into JSON, one object per message, as 'gpsdecode -j' prints them");
  decode_cmd->footer(
      "\nOutput (stdout): one JSON object per line with gpsd's field names, units and rounding\n"
      "(lat/lon in degrees, speed in knots, course and heading in compass degrees) and gpsd's\n"
      "way of showing 'not available' (heading 511, course 360.0, lat 91.0, speed \"nan\").\n"
      "Type 24 halves are printed as gpsdecode prints them: a part B merged with the part A heard\n"
      "before it on the same channel; lone halves only with --split24. Other message types\n"
      "(4, 6, 8, ...) are counted in the summary, not printed.\n"
      "Diagnostics (stderr): every rejected line with its number and reason, then a summary by\n"
      "type and by cause. Stricter than gpsd: lines without a valid checksum, with a damaged tag\n"
      "block, or with text after the checksum other than ',receiver metadata' are rejected.");
  decode_cmd->add_option("FILE", decode.input, "NMEA log to read, or - for standard input (default)");
  decode_cmd->add_flag("--split24", split24,
                       "Also print lone type 24 halves, with \"part\": \"A\"/\"B\" (gpsdecode --split24)");
  decode_cmd->add_flag("--signed-turn", decode.json.signed_turn,
                       "Print the rate of turn with its sign (negative to port); gpsd drops the sign");
  decode_cmd->add_flag("--provenance", decode.json.origin,
                       "Add an \"origin\" object: source lines, talker, channel, station and time");
  decode_cmd->add_flag("-q,--quiet", decode.quiet, "Do not list rejected lines, only the summary");
  AddReassemblyOptions(decode_cmd, decode_timeout_s, decode.reassembly);

  vfleet::ais_cli::ContactsOptions contacts;
  double contacts_timeout_s = 10.0;
  std::string origin_text;
  double stale_after_s = 360.0;
  double forget_after_s = 900.0;
  auto* contacts_cmd = app.add_subcommand(
      "contacts", "Decode an NMEA log into contacts and print the contact table at end of input");
  contacts_cmd->footer(
      "\nOne JSON object per contact (position and static reports merged per MMSI), in the local\n"
      "frame of --origin: x east and y north in metres, angles in degrees counter-clockwise from\n"
      "east, speeds in m/s, null where unknown. Rejected lines and the summary go to stderr as\n"
      "with 'decode'.");
  contacts_cmd->add_option("FILE", contacts.input, "NMEA log to read, or - for standard input (default)");
  contacts_cmd->add_option("--origin", origin_text, "Local frame origin: LAT,LON in degrees")->required();
  contacts_cmd->add_option("--stale-after", stale_after_s,
                           "Seconds without a position report before a contact is stale (default 360)")
      ->check(vfleet::service::Positive());
  contacts_cmd->add_option("--forget-after", forget_after_s,
                           "Seconds without any report before a contact is dropped (default 900)")
      ->check(vfleet::service::Positive());
  contacts_cmd->add_flag("-q,--quiet", contacts.quiet, "Do not list rejected lines, only the summary");
  AddReassemblyOptions(contacts_cmd, contacts_timeout_s, contacts.reassembly);

  vfleet::ais_cli::SimulateOptions simulate;
  std::string simulate_origin, simulate_centre, simulate_scenario;
  bool no_pace = false;
  auto* simulate_cmd = app.add_subcommand(
      "simulate", "Send simulated AIS traffic (a seeded crowd of class A and B vessels) as NMEA over UDP at real rate");
  simulate_cmd->footer(
      "\nEach vessel reports at ITU-R M.1371's rates for a vessel under way and turning: class A\n"
      "every 3 1/3 s (2 s at 14 knots or more) with type 5 every 6 min, class B every 30 s with\n"
      "type 24 A and B every 6 min: about 300 sentences a second for 1000 vessels. Vessels start\n"
      "inside the circle (--centre, --radius-m) and turn back to it. The same seed sends the same\n"
      "sentences at the same times. One sentence per datagram, to 127.0.0.1 unless --udp says\n"
      "otherwise; a scenario takes it with `ais: {udp_port: PORT}`.");
  simulate_cmd->add_option("--vessels", simulate.traffic.vessels, "How many vessels (default 1000)")
      ->check(CLI::Range(1, 1000000));
  simulate_cmd->add_option("--seed", simulate.traffic.seed, "Seed of the traffic (default 1)");
  simulate_cmd->add_option("--class-b", simulate.traffic.class_b_share, "Share of class B vessels, 0 to 1 (default 0.3)")
      ->check(vfleet::service::FiniteIn(0.0, 1.0));
  simulate_cmd->add_option("--radius-m", simulate.traffic.radius_m, "Radius of the traffic's circle (default 2000)")
      ->check(vfleet::service::Positive(vfleet::scenario::kFarthestM));
  simulate_cmd->add_option("--centre", simulate_centre, "Centre of the circle in the local frame: X,Y in metres (default 0,0)");
  simulate_cmd->add_option("--max-speed", simulate.traffic.max_speed_mps, "Fastest vessel, m/s (default 12)")
      ->check(vfleet::service::FiniteIn(1.6, 50.0));
  simulate_cmd->add_option("--origin", simulate_origin, "Local frame origin: LAT,LON in degrees (default 48.38,-4.49)");
  simulate_cmd->add_option("--scenario", simulate_scenario, "Take the origin from this scenario file");
  simulate_cmd->add_option("--duration", simulate.duration_s, "Seconds to send for (default: until stopped)")
      ->check(vfleet::service::Positive());
  simulate_cmd->add_option("--udp", simulate.udp, "Where to send: IPV4:PORT (default 127.0.0.1:10110)");
  simulate_cmd->add_flag("--print", simulate.print, "Write the sentences to stdout instead");
  simulate_cmd->add_flag("--no-pace", no_pace, "With --print and --duration: all at once, not at real rate");

  vfleet::ais_broadcast::BroadcastOptions broadcast;
  auto* broadcast_cmd = vfleet::ais_broadcast::AddBroadcastCommand(app, broadcast);

  if (const auto exit_status = vfleet::service::ParseCommandLine(app, argc, argv)) return *exit_status;

  try {
    if (*broadcast_cmd) return vfleet::ais_broadcast::RunBroadcast(broadcast);
    if (*simulate_cmd) {
      if (!simulate_origin.empty() && !simulate_scenario.empty()) {
        std::cerr << "vfleet-ais simulate: give --origin or --scenario, not both\n";
        return 2;
      }
      if (!simulate_origin.empty() && !ParseLatLon(simulate_origin, simulate.traffic.origin)) {
        std::cerr << "--origin: expected LAT,LON with latitude in [-90, 90] and longitude in "
                     "[-180, 180] degrees, got '" << simulate_origin << "'\n";
        return 2;
      }
      if (!simulate_scenario.empty()) {
        auto scenario = vfleet::scenario::LoadScenario(simulate_scenario);
        if (!scenario) {
          std::cerr << vfleet::ToString(scenario.errors()) << '\n';
          return 2;
        }
        simulate.traffic.origin = scenario->origin;
      }
      if (!simulate_centre.empty()) {
        double x = 0, y = 0;
        char comma = 0, extra = 0;
        if (std::sscanf(simulate_centre.c_str(), "%lf %c %lf %c", &x, &comma, &y, &extra) != 3 || comma != ',' ||
            !std::isfinite(x) || !std::isfinite(y) || std::abs(x) > vfleet::scenario::kFarthestM ||
            std::abs(y) > vfleet::scenario::kFarthestM) {
          std::cerr << "--centre: expected X,Y in metres, each within 1e6 of the origin, got '" << simulate_centre
                    << "'\n";
          return 2;
        }
        simulate.traffic.centre_m = {x, y};
      }
      simulate.paced = !no_pace;
      return vfleet::ais_cli::RunSimulate(simulate, std::cout, std::cerr);
    }
    if (*decode_cmd) {
      decode.json.type24 = split24 ? vfleet::ais_cli::Type24Mode::kSplit : vfleet::ais_cli::Type24Mode::kMerged;
      decode.reassembly.timeout_ns = SecondsToNs(decode_timeout_s);
      return vfleet::ais_cli::RunDecode(decode, std::cout, std::cerr);
    }
    if (*contacts_cmd) {
      vfleet::GeoPoint origin;
      if (!ParseLatLon(origin_text, origin)) {
        std::cerr << "--origin: expected LAT,LON with latitude in [-90, 90] and longitude in "
                     "[-180, 180] degrees, got '" << origin_text << "'\n";
        return 2;
      }
      if (forget_after_s < stale_after_s) {
        std::cerr << "--forget-after must not be shorter than --stale-after\n";
        return 2;
      }
      contacts.origin = origin;
      contacts.table.stale_after_ns = SecondsToNs(stale_after_s);
      contacts.table.forget_after_ns = SecondsToNs(forget_after_s);
      contacts.reassembly.timeout_ns = SecondsToNs(contacts_timeout_s);
      return vfleet::ais_cli::RunContacts(contacts, std::cout, std::cerr);
    }
  } catch (const vfleet::transport::EndpointRefused& e) {
    std::cerr << "vfleet-ais: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vfleet-ais: " << e.what() << '\n';
    return 1;
  }
  return 2;
}
