// vfleet-bench-encounters: the randomized encounter suite (encounter_suite.hpp), the paper's
// reactive avoidance, the predictive one and the predictive one without the fleet boats' intent
// side by side on the same encounters, in one run.
//
//   vfleet-bench-encounters [--encounters N] [--seed S] [--jobs J] [--out DIR] [--readme FILE]
//
// Prints a table of collision rates, separations, time lost and dead ends for each avoidance;
// writes DIR/encounters.csv (one row per encounter and avoidance), DIR/summary.md and the
// services' logs (DIR/services.log); --readme replaces the part of FILE between
// <!-- encounters:begin --> and <!-- encounters:end --> with the summary.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "common/transport/topics.hpp"
#include "tests/bench/encounters/encounter_suite.hpp"
#include "tests/support/in_process_fleet.hpp"

namespace vfleet::bench {
namespace {

struct Options {
  int encounters = 1000;
  std::uint64_t seed = 1;
  int jobs = 2;
  std::string out = "out/bench/encounters";
  std::string readme;
};

struct RunResult {
  bool arrived = false;
  double arrival_s = 0;
  double min_clearance_m = 1e9;  // hull to hull (centres minus both radii); < 0: a collision
  int dead_ends = 0;              // the boat's own dead_end events (common/mission/dead_end.hpp), before arriving
  int unavoidable = 0;            // of which "a collision can no longer be avoided"
  std::vector<TrackPoint> track;
};

// Runs a scenario until the boat "own" passes x = kGoalX or the scenario's duration ends.
RunResult Run(const scenario::Scenario& s, bool share_intent = true) {
  test::InProcessFleet::Options options;
  options.share_intent = share_intent;
  test::InProcessFleet fleet(s, options);
  transport::Bus& probe = fleet.Join("bench");
  auto states = transport::MakeReader(probe, transport::kFleetStateTopic);
  auto events = transport::MakeReader(probe, transport::InPartition(transport::kEventTopic, transport::kAnyPartition));
  RunResult r;
  auto take = [&] {
    for (const auto& e : events->Take()) {
      if (e.kind != msgs::EventKind::kDeadEnd || e.subject != "own" || r.arrived) continue;
      ++r.dead_ends;
      r.unavoidable += e.other == "unavoidable";
    }
    for (const auto& f : states->Take()) {
      const double t = static_cast<double>(f.stamp_ns) * 1e-9;
      const msgs::VehicleState* own = nullptr;
      for (const auto& st : f.states) own = st.vehicle_id == "own" ? &st : own;
      if (!own || r.arrived) continue;
      const Eigen::Vector2d p(own->x_m, own->y_m), v(own->vx_mps, own->vy_mps);
      r.track.push_back({t, p, v});
      for (const auto& st : f.states) {
        if (&st == own) continue;
        const double c = (Eigen::Vector2d(st.x_m, st.y_m) - p).norm() - st.length_m / 2 - kBoatLength / 2;
        r.min_clearance_m = std::min(r.min_clearance_m, c);
      }
      for (const auto& ob : s.obstacles) {
        const double c = (ob.PositionAt(t) - p).norm() - ob.radius_m - kBoatLength / 2;
        r.min_clearance_m = std::min(r.min_clearance_m, c);
      }
      if (own->x_m >= kGoalX) {
        r.arrived = true;
        r.arrival_s = t;
      }
    }
    return r.arrived || fleet.physics().finished();
  };
  fleet.RunUntil(take, std::chrono::hours(1));
  return r;
}

struct Row {
  Encounter e;
  double alone_s = 0;
  RunResult by[kAvoidances];
  bool fleet_boats = false;  // one of the others is a fleet boat (the only ones with an intent)
};

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

std::string Fmt(const char* format, double v) {
  if (std::isnan(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string Summary(const std::vector<Row>& rows, const Options& o, double wall_s) {
  std::ostringstream md;
  int escapable = 0, sail = 0, boats = 0;
  for (const auto& r : rows) {
    escapable += r.e.escapable;
    sail += r.e.kind == vehicle::VesselKind::kSailboat;
    for (const auto& x : r.e.others) boats += x.fleet_boat;
  }
  md << rows.size() << " encounters (seed " << o.seed << "; " << sail << " with a sailboat, " << rows.size() - sail
     << " with a motorboat; " << boats << " of the others are fleet boats), each run alone, with the reactive avoidance"
     << ", with the predictive one, and with the predictive one where no boat shares its intent, lock-step on "
        "the in-process fleet; " << escapable
     << " where escape is kinematically possible; " << Fmt("%.0f", wall_s) << " s wall in all.\n\n";
  md << "| avoidance | collisions | in escapable encounters | in the others | smallest clearance (m) | "
        "5th percentile (m) | median (m) | time lost, median (s) | 95th percentile (s) | not arrived | dead ends "
        "reported | of which unavoidable |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (int a = 0; a < kAvoidances; ++a) {
    int coll = 0, coll_esc = 0, coll_other = 0, not_arrived = 0, dead_ends = 0, unavoidable = 0;
    std::vector<double> clear, lost;
    for (const auto& r : rows) {
      const RunResult& x = r.by[a];
      const bool hit = x.min_clearance_m < 0;
      coll += hit;
      (r.e.escapable ? coll_esc : coll_other) += hit;
      clear.push_back(x.min_clearance_m);
      if (x.arrived) lost.push_back(x.arrival_s - r.alone_s);
      not_arrived += !x.arrived;
      dead_ends += x.dead_ends;
      unavoidable += x.unavoidable;
    }
    md << "| " << AvoidanceName(static_cast<Avoidance>(a)) << " | " << coll << "/" << rows.size() << " ("
       << Fmt("%.1f", 100.0 * coll / rows.size()) << " %) | " << coll_esc << "/" << escapable << " | " << coll_other
       << "/" << rows.size() - escapable << " | " << Fmt("%.1f", Quantile(clear, 0)) << " | "
       << Fmt("%.1f", Quantile(clear, 0.05)) << " | " << Fmt("%.1f", Quantile(clear, 0.5)) << " | "
       << Fmt("%.1f", Quantile(lost, 0.5)) << " | " << Fmt("%.1f", Quantile(lost, 0.95)) << " | " << not_arrived
       << " | " << dead_ends << " | " << unavoidable << " |\n";
  }
  // By geometry of the first other vessel and by the boat's kind.
  md << "\n| boat | first other | encounters | collisions, reactive | collisions, predictive | "
        "median clearance, reactive (m) | predictive (m) |\n|---|---|---|---|---|---|---|\n";
  for (const char* kind : {"motorboat", "sailboat"}) {
    for (const char* g : {"head-on", "crossing-starboard", "crossing-port", "overtaking", "overtaken"}) {
      int n = 0, c[2] = {0, 0};
      std::vector<double> cl[2];
      for (const auto& r : rows) {
        const bool sailboat = r.e.kind == vehicle::VesselKind::kSailboat;
        if (sailboat != (std::string(kind) == "sailboat") || r.e.others.front().geometry != g) continue;
        ++n;
        for (int a = 0; a < 2; ++a) {
          c[a] += r.by[a].min_clearance_m < 0;
          cl[a].push_back(r.by[a].min_clearance_m);
        }
      }
      md << "| " << kind << " | " << g << " | " << n << " | " << c[0] << " | " << c[1] << " | "
         << Fmt("%.1f", Quantile(cl[0], 0.5)) << " | " << Fmt("%.1f", Quantile(cl[1], 0.5)) << " |\n";
    }
  }
  // What the fleet boats' intent adds: the encounters with another fleet boat, predictive with
  // and without it (the others are the same runs twice: no scripted vessel has an intent).
  md << "\n| encounters with a fleet boat | runs | collisions | smallest clearance (m) | 5th percentile (m) | "
        "median (m) | time lost, median (s) | 95th percentile (s) | dead ends reported |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (const Avoidance a : {Avoidance::kPredictive, Avoidance::kPredictiveNoIntent}) {
    int n = 0, coll = 0, dead_ends = 0;
    std::vector<double> clear, lost;
    for (const auto& r : rows) {
      if (!r.fleet_boats) continue;
      const RunResult& x = r.by[static_cast<int>(a)];
      ++n;
      coll += x.min_clearance_m < 0;
      clear.push_back(x.min_clearance_m);
      if (x.arrived) lost.push_back(x.arrival_s - r.alone_s);
      dead_ends += x.dead_ends;
    }
    md << "| " << AvoidanceName(a) << " | " << n << " | " << coll << " | " << Fmt("%.1f", Quantile(clear, 0)) << " | "
       << Fmt("%.1f", Quantile(clear, 0.05)) << " | " << Fmt("%.1f", Quantile(clear, 0.5)) << " | "
       << Fmt("%.1f", Quantile(lost, 0.5)) << " | " << Fmt("%.1f", Quantile(lost, 0.95)) << " | " << dead_ends
       << " |\n";
  }
  return md.str();
}

void WriteCsv(const std::vector<Row>& rows, const std::string& path) {
  std::ofstream out(path);
  out << "index,boat,wind_from_deg,wind_mps,others,geometry,escapable,alone_s,avoidance,collided,min_clearance_m,"
         "arrived,time_lost_s,dead_ends,unavoidable\n";
  for (const auto& r : rows) {
    for (int a = 0; a < kAvoidances; ++a) {
      const RunResult& x = r.by[a];
      out << r.e.index << ',' << (r.e.kind == vehicle::VesselKind::kSailboat ? "sailboat" : "motorboat") << ','
          << Fmt("%.1f", r.e.wind_from_rad * 180 / M_PI) << ',' << Fmt("%.2f", r.e.wind_mps) << ',' << r.e.others.size()
          << ',' << r.e.Geometry() << ',' << r.e.escapable << ',' << Fmt("%.1f", r.alone_s) << ','
          << '"' << AvoidanceName(static_cast<Avoidance>(a)) << '"' << ',' << (x.min_clearance_m < 0) << ','
          << Fmt("%.2f", x.min_clearance_m) << ',' << x.arrived << ','
          << (x.arrived ? Fmt("%.1f", x.arrival_s - r.alone_s) : "") << ',' << x.dead_ends << ',' << x.unavoidable
          << '\n';
    }
  }
}

bool ReplaceInReadme(const std::string& path, const std::string& text) {
  std::ifstream in(path);
  std::stringstream buf;
  buf << in.rdbuf();
  std::string s = buf.str();
  const std::string begin = "<!-- encounters:begin -->", end = "<!-- encounters:end -->";
  const auto b = s.find(begin), e = s.find(end);
  if (b == std::string::npos || e == std::string::npos || e < b) return false;
  s = s.substr(0, b + begin.size()) + "\n" + text + s.substr(e);
  std::ofstream(path) << s;
  return true;
}

int Main(const Options& o) {
  std::vector<Row> rows(static_cast<std::size_t>(o.encounters));
  std::atomic<int> next{0}, done{0};
  std::mutex print;
  const auto start = std::chrono::steady_clock::now();
  auto work = [&] {
    for (int i = next++; i < o.encounters; i = next++) {
      Row& row = rows[static_cast<std::size_t>(i)];
      row.e = DrawBoat(o.seed, i);
      const RunResult alone = Run(AloneScenario(row.e, 900));
      if (!alone.arrived) throw std::runtime_error("encounter " + std::to_string(i) + ": the boat alone did not arrive");
      row.alone_s = alone.arrival_s;
      DrawOthers(o.seed, row.e, alone.track);
      for (const auto& x : row.e.others) row.fleet_boats = row.fleet_boats || x.fleet_boat;
      for (int a = 0; a < kAvoidances; ++a) {
        const auto avoidance = static_cast<Avoidance>(a);
        row.by[a] = Run(EncounterScenario(row.e, avoidance, 2 * alone.arrival_s + 120),
                        avoidance != Avoidance::kPredictiveNoIntent);
        row.by[a].track.clear();
      }
      const int n = ++done;
      if (n % 50 == 0 || n == o.encounters) {
        std::lock_guard<std::mutex> lock(print);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::cout << "  " << n << "/" << o.encounters << " encounters, " << Fmt("%.0f", s) << " s" << std::endl;
      }
    }
  };
  std::vector<std::thread> threads;
  std::exception_ptr failure;
  std::mutex failure_mutex;
  for (int j = 0; j < o.jobs; ++j) {
    threads.emplace_back([&] {
      try {
        work();
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        failure = std::current_exception();
        next = o.encounters;
      }
    });
  }
  for (auto& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string md = Summary(rows, o, wall);
  std::cout << '\n' << md;
  WriteCsv(rows, o.out + "/encounters.csv");
  std::ofstream(o.out + "/summary.md") << md;
  std::cout << "\nper encounter: " << o.out << "/encounters.csv\n";
  if (!o.readme.empty()) {
    if (!ReplaceInReadme(o.readme, md)) {
      std::cerr << "vfleet-bench-encounters: " << o.readme << " has no encounters:begin/end markers\n";
      return 1;
    }
    std::cout << "the summary replaced the encounters part of " << o.readme << '\n';
  }
  return 0;
}

}  // namespace
}  // namespace vfleet::bench

int main(int argc, char** argv) {
  vfleet::bench::Options o;
  const std::string usage =
      "usage: vfleet-bench-encounters [--encounters N] [--seed S] [--jobs J] [--out DIR] [--readme FILE]\n"
      "  the randomized encounter suite: the paper's reactive avoidance, the predictive one, and the predictive\n"
      "  one without the fleet boats' intent, on the same encounters (defaults: 1000 encounters, seed 1,\n"
      "  2 jobs, out/bench/encounters)\n";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "vfleet-bench-encounters: " << a << " needs a value\n" << usage;
        std::exit(2);
      }
      return argv[++i];
    };
    try {
      if (a == "--encounters") o.encounters = std::stoi(value());
      else if (a == "--seed") o.seed = std::stoull(value());
      else if (a == "--jobs") o.jobs = std::stoi(value());
      else if (a == "--out") o.out = value();
      else if (a == "--readme") o.readme = value();
      else if (a == "-h" || a == "--help") {
        std::cout << usage;
        return 0;
      } else {
        std::cerr << "vfleet-bench-encounters: unknown option " << a << '\n' << usage;
        return 2;
      }
    } catch (const std::exception&) {
      std::cerr << "vfleet-bench-encounters: " << a << " needs a number\n" << usage;
      return 2;
    }
  }
  if (o.encounters < 1 || o.jobs < 1) {
    std::cerr << "vfleet-bench-encounters: --encounters and --jobs must be at least 1\n";
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) {
    std::cerr << "vfleet-bench-encounters: cannot create " << o.out << '\n';
    return 1;
  }
  // The services log every phase change and collision to stderr: keep them out of the table.
  if (!std::freopen((o.out + "/services.log").c_str(), "w", stderr)) {
    std::cerr << "vfleet-bench-encounters: cannot write " << o.out << "/services.log\n";
    return 1;
  }
  try {
    return vfleet::bench::Main(o);
  } catch (const std::exception& e) {
    std::cout << "vfleet-bench-encounters: " << e.what() << '\n';
    return 1;
  }
}
