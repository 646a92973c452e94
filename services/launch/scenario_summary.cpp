#include "services/launch/scenario_summary.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

#include "common/core/angles.hpp"
#include "common/core/number_text.hpp"

namespace vfleet::launch {
namespace {

std::string Point(const Eigen::Vector2d& p) { return "(" + ShortNumber(p.x()) + ", " + ShortNumber(p.y()) + ")"; }

std::string Seconds(double s) { return ShortNumber(s) + " s"; }

std::string ClockLine(const scenario::ClockConfig& c) {
  std::string mode = "lock-step";
  if (c.mode == msgs::ClockMode::kRealTime) mode = "real time";
  if (c.mode == msgs::ClockMode::kScaled) mode = "scaled, " + ShortNumber(c.speed) + " simulated s per wall s";
  std::string line = mode + ", " + Seconds(c.duration_s) + " simulated at a " + Seconds(c.period_s) + " period";
  if (c.mode == msgs::ClockMode::kLockStep) line += ", a boat waited for up to " + Seconds(c.step_timeout_s);
  return line + ", watchdog " + Seconds(c.watchdog_s);
}

std::string MissionText(const scenario::BoatConfig& b) {
  if (!b.mission) return "no mission: idles until one is pushed";
  const mission::MissionSpec& m = *b.mission;
  std::string phases;
  for (const auto& p : m.phases) phases += (phases.empty() ? "" : ", ") + p.name;
  std::string text = "mission '" + m.name + "', " + std::to_string(m.phases.size()) +
                     (m.phases.size() == 1 ? " phase (" : " phases (") + phases + ")";
  if (!b.mission_path.empty()) text += " from " + b.mission_path;
  return text;
}

// The contacts, not boats of the fleet, that a boat's mission names in its conditions and
// bindings, in the order named.
std::vector<std::string> WatchedContacts(const scenario::Scenario& s, const scenario::BoatConfig& b) {
  std::vector<std::string> named;
  if (!b.mission) return named;
  const auto add = [&](const std::string& id) {
    if (!id.empty() && !s.FindBoat(id) && std::find(named.begin(), named.end(), id) == named.end()) named.push_back(id);
  };
  for (const auto& phase : b.mission->phases) {
    for (const auto& t : phase.transitions) add(t.contact_id);
    for (const auto& binding : phase.bindings) add(binding.contact_id);
  }
  return named;
}

std::string ObstacleText(const scenario::ObstacleConfig& o) {
  std::string text = "radius " + ShortNumber(o.radius_m) + " m, ";
  if (!o.waypoints.empty()) {
    text += std::to_string(o.waypoints.size()) + " waypoints from t = " + Seconds(o.waypoints.front().t_s) + " to " +
            Seconds(o.waypoints.back().t_s);
  } else if (o.velocity.isZero()) {
    text += "still at " + Point(o.start);
  } else {
    text += "from " + Point(o.start) + " at " + Point(o.velocity) + " m/s";
  }
  return o.name != o.id ? text + " ('" + o.name + "')" : text;
}

std::string Window(double from_s, double to_s) {
  if (to_s < scenario::kNoTimeLimitS) return ", from t = " + Seconds(from_s) + " to " + Seconds(to_s);
  return from_s > 0 ? ", from t = " + Seconds(from_s) : "";
}

// What a check asks, with its limits (its name may be the scenario's own words).
std::string CheckTerms(const scenario::CheckConfig& c) {
  using scenario::CheckKind;
  switch (c.kind) {
    case CheckKind::kNoCollision:
      return "no collision";  // the default name says it all
    case CheckKind::kMinSeparation:
      if (c.boat.empty() && c.other.empty()) {
        return "the boats at least " + ShortNumber(c.min_m) + " m (centre to centre) from each other and every contact";
      }
      return (c.boat.empty() ? std::string("every boat") : c.boat) + " at least " + ShortNumber(c.min_m) +
             " m (centre to centre) from " + (c.other.empty() ? std::string("every other boat and contact") : c.other);
    case CheckKind::kPhaseReached:
      return c.boat + " enters phase '" + c.phase + "'" +
             (c.before_s < scenario::kNoTimeLimitS ? " before t = " + Seconds(c.before_s) : std::string());
    case CheckKind::kInsideArea:
    case CheckKind::kOutsideArea: {
      const bool inside = c.kind == CheckKind::kInsideArea;
      std::string text = c.boat + (c.at_end ? " at the end of the window" : inside ? " always" : " once") +
                         (inside ? " inside" : " outside") + " a polygon of " + std::to_string(c.polygon.size()) +
                         " vertices";
      if (c.by_m > 0) {
        text += inside ? " (or at most " + ShortNumber(c.by_m) + " m out)"
                       : (c.at_end ? " by at least " : " by more than ") + ShortNumber(c.by_m) + " m";
      }
      text += Window(c.from_s, c.to_s);
      if (!c.phase.empty()) text += ", until it enters phase '" + c.phase + "'";
      return text;
    }
    case CheckKind::kRadialError:
      return c.boat + " within " + ShortNumber(c.max_m) + " m of the circle of radius " + ShortNumber(c.radius_m) +
             " m about " + Point(c.centre) + Window(c.from_s, c.to_s);
  }
  return "";
}

std::string PolicyText(const scenario::RestartPolicy& p) {
  std::string text(scenario::RestartName(p.restart));
  if (p.restart != scenario::Restart::kNever) {
    text += ", at most " + std::to_string(p.max_restarts) + " restarts, after " + Seconds(p.backoff_s) +
            " doubling to " + Seconds(p.max_backoff_s);
  }
  return text;
}

}  // namespace

std::string DescribeRun(const scenario::Scenario& s, const LaunchOptions& o, const CheckedOptions& checked) {
  const std::optional<transport::DiscoveryServer>& discovery_server = checked.discovery_server;
  std::ostringstream out;
  out << "scenario '" << s.name << "' (" << s.path << "): valid\n";
  out << "  clock      " << ClockLine(s.clock) << "\n";
  if (o.duration_s) out << "             --duration " << Seconds(*o.duration_s) << " in place of the scenario's\n";
  out << "  origin     " << ShortNumber(s.origin.lat_deg) << ", " << ShortNumber(s.origin.lon_deg) << " (lat, lon)\n";
  out << "  wind       ";
  if (s.wind.speed_mps == 0 && s.wind.gust_mps == 0) {
    out << "none\n";
  } else {
    out << "from " << ShortNumber(RadToDeg(s.wind.from_rad)) << " deg at " << ShortNumber(s.wind.speed_mps) << " m/s";
    if (s.wind.gust_mps > 0) out << ", gusts " << ShortNumber(s.wind.gust_mps) << " m/s (seed " << s.wind.seed << ")";
    out << "\n";
  }
  out << "  current    " << (s.current_mps.isZero() ? std::string("none") : Point(s.current_mps) + " m/s") << "\n";
  out << "  boats      " << s.boats.size() << "\n";
  for (const auto& b : s.boats) {
    out << "    " << b.id << ": " << vehicle::KindName(b.kind) << ", " << ShortNumber(b.length_m) << " m, from "
        << Point(b.start) << " heading " << ShortNumber(RadToDeg(b.heading_rad)) << " deg";
    if (b.start_delay_s > 0) out << ", started " << Seconds(b.start_delay_s) << " late (wall time)";
    if (!b.share_intent) out << ", shares no intent";
    out << "; " << MissionText(b) << "\n";
  }
  out << "  obstacles  " << s.obstacles.size() << "\n";
  for (const auto& ob : s.obstacles) out << "    " << ob.id << ": " << ObstacleText(ob) << "\n";
  for (const auto& overlap : scenario::StartOverlaps(s)) {
    out << "  [WARN] " << scenario::StartOverlapText(overlap) << "\n";
  }
  out << "  ais        ";
  if (s.ais.files.empty() && s.ais.udp_port == 0) {
    out << "none\n";
  } else {
    out << s.ais.files.size() << (s.ais.files.size() == 1 ? " NMEA file" : " NMEA files");
    if (s.ais.udp_port != 0) out << ", UDP on 127.0.0.1:" << s.ais.udp_port;
    out << ", stale after " << Seconds(s.ais.stale_after_s) << "\n";
    for (const auto& f : s.ais.files) out << "    " << f << "\n";
  }
  if (s.ais.range_m > 0) {
    out << "  range      each boat hears the contacts within " << ShortNumber(s.ais.range_m)
        << " m of it, from lists of its own (ais.range_m)\n";
    // A condition or binding about a contact sees it only in range: said, since nothing else
    // would tell why a phase never switches. The fleet's own boats come from the fleet state.
    for (const auto& b : s.boats) {
      const std::vector<std::string> watched = WatchedContacts(s, b);
      if (watched.empty()) continue;
      std::string names;
      for (const auto& id : watched) names += (names.empty() ? "" : ", ") + id;
      out << "    " << b.id << "'s mission watches " << names << ": it sees " << (watched.size() == 1 ? "it" : "them")
          << " only within " << ShortNumber(s.ais.range_m) << " m of itself\n";
    }
  }
  out << "  checks     " << s.checks.size() << (s.checks.empty() ? " (the run passes if it completes)\n" : "\n");
  for (const auto& c : s.checks) {
    const std::string terms = CheckTerms(c);
    out << "    " << c.name << (terms == c.name ? "" : ": " + terms) << "\n";
  }
  out << "  restarts   " << PolicyText(o.supervision.defaults) << "\n";
  for (const auto& [process, policy] : o.supervision.processes) {
    out << "    " << process << ": " << PolicyText(policy) << "\n";
  }
  out << "  start      every process discovered within " << Seconds(o.start_timeout_s)
      << " (--start-timeout), else the run starts without those missing\n";
  out << "  domain     ";
  if (o.domain_given) out << o.dds.domain_id << "\n";
  else out << "the first free of " << kFirstDefaultDomain << ".." << kLastDefaultDomain << " when it starts\n";
  out << "  transport  " << checked.transport << "\n";
  out << "  security   "
      << (o.dds.security.empty() ? std::string("none") : "DDS Security from " + o.dds.security + ": every identity valid")
      << "\n";
  out << "  discovery  ";
  if (discovery_server) {
    out << "Fast DDS discovery server on " << discovery_server->ToString() << " (" << checked.discovery_program << ")\n";
  }
  else out << "simple (each participant announces itself)\n";
  std::vector<std::string> processes;
  if (discovery_server) processes.push_back("discovery");
  if (o.record) processes.push_back("record");
  if (!o.view.empty()) processes.push_back("view");
  if (RunsBroadcaster(s)) processes.push_back("ais");
  for (const auto& b : s.boats) processes.push_back("boat-" + b.id);
  processes.push_back("shore");
  processes.push_back("physics");
  out << "  processes  " << processes.size() << ":";
  for (const auto& p : processes) out << " " << p;
  out << "\n";
  return out.str();
}

}  // namespace vfleet::launch
