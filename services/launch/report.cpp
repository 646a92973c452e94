#include "services/launch/report.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "common/core/angles.hpp"
#include "common/msgs/names.hpp"
#include "common/plot/canvas.hpp"

namespace vfleet::launch {
namespace {

double CompassFree(double rad) { return RadToDeg(rad); }

}  // namespace

void WriteCsvAndEvents(const Record& r, const std::string& dir) {
  std::FILE* states = std::fopen((dir + "/states.csv").c_str(), "w");
  std::fprintf(states, "t_s,vehicle,x_m,y_m,heading_deg,speed_mps,step\n");
  for (const auto& s : r.states) {
    std::fprintf(states, "%.3f,%s,%.4f,%.4f,%.3f,%.4f,%llu\n", s.t_s, s.vehicle.c_str(), s.x_m, s.y_m,
                 CompassFree(s.heading_rad), s.speed_mps, static_cast<unsigned long long>(s.step));
  }
  std::fclose(states);
  std::FILE* contacts = std::fopen((dir + "/contacts.csv").c_str(), "w");
  std::fprintf(contacts, "t_s,contact,source,x_m,y_m,course_deg,speed_mps,radius_m,step\n");
  for (const auto& c : r.contacts) {
    std::fprintf(contacts, "%.3f,%s,%s,%.4f,%.4f,%.3f,%.4f,%.2f,%llu\n", c.t_s, c.id.c_str(), std::string(msgs::SourceName(c.source)).c_str(), c.x_m,
                 c.y_m, CompassFree(c.course_rad), c.speed_mps, c.radius_m, static_cast<unsigned long long>(c.step));
  }
  std::fclose(contacts);
  std::FILE* statuses = std::fopen((dir + "/statuses.csv").c_str(), "w");
  std::fprintf(statuses, "t_s,vehicle,mode,phase,revision,failsafe,nearest_contact,nearest_m,dead_end\n");
  for (const auto& s : r.statuses) {
    // failsafe may name two ("stale_contacts,lost_shore"): quoted.
    std::fprintf(statuses, "%.3f,%s,%s,%s,%u,\"%s\",%s,%.4f,%s\n", s.t_s, s.vehicle.c_str(),
                 std::string(msgs::ModeName(s.mode)).c_str(), s.phase.c_str(), s.revision, s.failsafe.c_str(),
                 s.nearest_contact.c_str(), s.nearest_contact_m, s.dead_end.c_str());
  }
  std::fclose(statuses);
  std::ofstream events(dir + "/events.jsonl");
  for (const auto& e : r.events) {
    nlohmann::json j = {{"t_s", static_cast<double>(e.stamp_ns) * 1e-9}, {"kind", std::string(msgs::EventName(e.kind))}, {"source", e.source},
                        {"subject", e.subject}, {"other", e.other}, {"detail", e.detail}, {"x_m", e.x_m}, {"y_m", e.y_m}};
    events << j.dump() << '\n';
  }
}

void WriteSummary(const scenario::Scenario& s, const Record& r, const std::vector<CheckResult>& checks, const RunInfo& info,
                  const std::string& path) {
  nlohmann::json j;
  bool passed = info.problems.empty();
  j["checks"] = nlohmann::json::array();
  for (const auto& c : checks) {
    passed = passed && c.passed;
    j["checks"].push_back({{"name", c.name}, {"passed", c.passed}, {"detail", c.detail}});
  }
  j["passed"] = passed;
  j["scenario"] = s.name;
  // Absolute: the run folder is read from anywhere (vfleet-view RUN_DIR), not only from where the
  // launcher was started.
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(s.path, ec);
  j["scenario_file"] = ec ? s.path : absolute.lexically_normal().string();
  j["domain_id"] = info.domain_id;
  j["simulated_s"] = r.last_t_s;
  j["wall_s"] = info.wall_s;
  j["problems"] = info.problems;
  // Steps whose fleet state the launcher did not hear (the record and its checks lack them).
  j["missed_state_steps"] = nlohmann::json::array();
  for (const auto& [first, last] : r.missed_state_steps) j["missed_state_steps"].push_back({first, last});
  // Each process once: a restarted one's CPU is summed over its runs, its memory the highest.
  nlohmann::json processes = nlohmann::json::object();
  for (const auto& p : info.processes) {
    nlohmann::json& jp = processes[p.name];
    if (jp.is_null()) jp = {{"exit_code", p.exit_code}, {"cpu_s", 0.0}, {"max_rss_kb", 0}, {"runs", 0}};
    jp["exit_code"] = p.exit_code;  // of the last run
    jp["cpu_s"] = jp["cpu_s"].get<double>() + p.cpu_s;
    jp["max_rss_kb"] = std::max(jp["max_rss_kb"].get<long>(), p.max_rss_kb);
    jp["runs"] = jp["runs"].get<int>() + 1;
  }
  j["processes"] = processes;
  j["faults"] = nlohmann::json::array();
  for (const auto& f : info.faults) {
    nlohmann::json jf = {{"process", f.process}, {"t_s", f.t_s}, {"cause", f.Cause()}};
    if (f.exit_code < 0) jf["signal"] = -f.exit_code; else jf["exit_code"] = f.exit_code;
    jf["restarted_at_t_s"] = f.restarted_at_t_s ? nlohmann::json(*f.restarted_at_t_s) : nlohmann::json(nullptr);
    j["faults"].push_back(jf);
  }
  nlohmann::json boats = nlohmann::json::object();
  std::map<std::string, double> travelled;
  std::map<std::string, const StateRow*> last;
  for (const auto& st : r.states) {
    if (auto it = last.find(st.vehicle); it != last.end()) travelled[st.vehicle] += std::hypot(st.x_m - it->second->x_m, st.y_m - it->second->y_m);
    last[st.vehicle] = &st;
  }
  for (const auto& b : s.boats) {
    nlohmann::json jb;
    jb["kind"] = std::string(vehicle::KindName(b.kind));
    jb["distance_m"] = travelled[b.id];
    if (auto it = r.status.find(b.id); it != r.status.end()) {
      jb["phase"] = it->second.phase;
      jb["mission_revision"] = it->second.mission_revision;
    }
    if (auto it = last.find(b.id); it != last.end()) jb["end"] = {it->second->x_m, it->second->y_m};
    boats[b.id] = jb;
  }
  j["boats"] = boats;
  std::ofstream(path) << j.dump(2) << '\n';
}

bool WriteTrackPlot(const scenario::Scenario& s, const Record& r, const std::string& path, std::string& error) {
  plot::Extent e;
  if (s.plot_extent) {
    e = {(*s.plot_extent)[0], (*s.plot_extent)[1], (*s.plot_extent)[2], (*s.plot_extent)[3]};
  } else {
    double xmin = 1e18, xmax = -1e18, ymin = 1e18, ymax = -1e18;
    auto grow = [&](double x, double y) {
      xmin = std::min(xmin, x); xmax = std::max(xmax, x); ymin = std::min(ymin, y); ymax = std::max(ymax, y);
    };
    for (const auto& st : r.states) grow(st.x_m, st.y_m);
    for (const auto& c : r.contacts) {
      if (c.source == msgs::ContactSource::kScripted) grow(c.x_m, c.y_m);
    }
    for (const auto& c : s.checks) for (const auto& p : c.polygon) grow(p.x(), p.y());
    if (xmin > xmax) { xmin = -50; xmax = 50; ymin = -50; ymax = 50; }
    const double span = std::max({xmax - xmin, ymax - ymin, 20.0});
    const double cx = (xmin + xmax) / 2, cy = (ymin + ymax) / 2;
    e = {cx - 0.55 * span, cx + 0.55 * span, cy - 0.55 * span, cy + 0.55 * span};
  }
  try {
    plot::Canvas canvas(path, e, s.name + ": tracks (" + std::to_string(static_cast<int>(r.last_t_s)) + " s simulated)", 1000, 900);
    for (const auto& c : s.checks) {
      if (c.polygon.size() >= 3) canvas.Polyline(c.polygon, {0.35, 0.35, 0.35}, 1.5, true, true);
      if (c.kind == scenario::CheckKind::kRadialError) canvas.Circle(c.centre, c.radius_m, {0.35, 0.35, 0.35}, 1.2);
    }
    std::map<std::string, std::vector<Eigen::Vector2d>> obstacles;
    for (const auto& c : r.contacts) {
      if (c.source != msgs::ContactSource::kFleet) obstacles[c.id].emplace_back(c.x_m, c.y_m);
    }
    for (const auto& [id, pts] : obstacles) {
      canvas.Polyline(pts, {0.85, 0.2, 0.2}, 1.8, false, true);
      canvas.Circle(pts.back(), 2.0, {0.85, 0.2, 0.2}, 1.5, true);
      canvas.Label(pts.back(), id, {0.7, 0.1, 0.1});
    }
    if (!obstacles.empty()) canvas.LegendEntry("obstacles / AIS contacts", {0.85, 0.2, 0.2});
    std::size_t i = 0;
    for (const auto& b : s.boats) {
      std::vector<Eigen::Vector2d> pts;
      double heading = 0;
      for (const auto& st : r.states) {
        if (st.vehicle != b.id) continue;
        pts.emplace_back(st.x_m, st.y_m);
        heading = st.heading_rad;
      }
      const plot::Rgb colour = plot::Palette(i++);
      canvas.LegendEntry(b.id + " (" + std::string(vehicle::KindName(b.kind)) + ")", colour);
      if (pts.empty()) continue;
      canvas.Polyline(pts, colour, 2.2);
      canvas.Dot(pts.front(), colour, 5);
      canvas.Triangle(pts.back(), heading, colour, 11);
      canvas.Label(pts.back(), b.id, colour);
    }
    for (const auto& ev : r.events) {
      if (ev.kind != msgs::EventKind::kCollision) continue;
      canvas.Circle({ev.x_m, ev.y_m}, 3.0, {1, 0, 0}, 3);
      canvas.Label({ev.x_m, ev.y_m}, "collision " + ev.subject + "/" + ev.other, {1, 0, 0});
    }
    if (!canvas.Finish()) {
      error = canvas.error();
      return false;
    }
  } catch (const std::exception& ex) {
    error = ex.what();
    return false;
  }
  return true;
}

}  // namespace vfleet::launch
