#include <catch2/catch.hpp>

#include <map>
#include <set>

#include "common/ais/decoder.hpp"
#include "common/ais/traffic.hpp"

using namespace vfleet::ais;

namespace {

std::size_t IndexOf(std::uint32_t mmsi) { return mmsi % 1000000U; }

}  // namespace

TEST_CASE("Traffic: the same options give the same sentences at the same times, another seed others") {
  TrafficOptions o;
  o.vessels = 50;
  TrafficSimulator a(o), b(o);
  o.seed = 2;
  TrafficSimulator c(o);
  // Read in different slices: what comes out does not depend on how often one asks.
  std::vector<TimedSentence> from_a = a.Until(120.0);
  std::vector<TimedSentence> from_b;
  for (double t = 0.05; t <= 120.0; t += 0.05) {
    for (auto& s : b.Until(t)) from_b.push_back(std::move(s));
  }
  for (auto& s : b.Until(120.0)) from_b.push_back(std::move(s));
  REQUIRE(from_a.size() == from_b.size());
  bool same = true;
  for (std::size_t i = 0; i < from_a.size(); ++i) same = same && from_a[i].sentence == from_b[i].sentence && from_a[i].t_s == from_b[i].t_s;
  CHECK(same);
  const std::vector<TimedSentence> from_c = c.Until(120.0);
  CHECK((from_c.size() != from_a.size() || from_c.front().sentence != from_a.front().sentence));
}

TEST_CASE("Traffic: a thousand vessels at ITU rates, every sentence valid, positions where the vessels are") {
  TrafficOptions o;
  o.vessels = 1000;
  o.seed = 7;
  TrafficSimulator sim(o);
  vfleet::LocalFrame frame(o.origin);
  Decoder decoder;
  std::size_t sentences = 0, lines = 0, positions = 0;
  std::set<std::uint32_t> class_a, class_b, named;
  double worst_m = 0;
  for (double t = 0.1; t <= 400.0; t += 0.1) {
    for (const TimedSentence& s : sim.Until(t)) {
      ++sentences;
      REQUIRE(s.t_s <= t);
      const FeedResult r = decoder.Feed(s.sentence, ++lines, static_cast<std::uint64_t>(s.t_s * 1e9));
      REQUIRE(r.rejections.empty());
      for (const DecodedMessage& m : r.messages) {
        std::optional<vfleet::GeoPoint> at;
        if (const auto* p = std::get_if<ClassAPositionReport>(&m.message)) {
          at = p->position;
          class_a.insert(p->header.mmsi);
        } else if (const auto* q = std::get_if<ClassBPositionReport>(&m.message)) {
          at = q->kinematics.position;
          class_b.insert(q->header.mmsi);
        } else if (const auto* v = std::get_if<StaticVoyageData>(&m.message)) {
          named.insert(v->header.mmsi);
        } else if (const auto* n = std::get_if<ClassBStaticA>(&m.message)) {
          named.insert(n->header.mmsi);
        }
        if (!at) continue;
        ++positions;
        const std::uint32_t mmsi = HeaderOf(m.message).mmsi;
        const double off = (frame.ToLocal(*at) - sim.PositionAt(IndexOf(mmsi), s.t_s)).norm();
        worst_m = std::max(worst_m, off);
      }
    }
  }
  // 1/10000 minute of latitude is 0.19 m.
  CHECK(worst_m < 0.3);
  CHECK(class_a.size() + class_b.size() == 1000);
  CHECK(class_b.size() > 250);
  CHECK(class_b.size() < 350);
  CHECK(named.size() == 1000);  // static data from every vessel within its 6 minutes
  const double per_s = static_cast<double>(sentences) / 400.0;
  INFO(per_s << " sentences a second, " << positions << " position reports");
  CHECK(per_s > 250);
  CHECK(per_s < 350);
}

TEST_CASE("Traffic: vessels stay about their circle") {
  TrafficOptions o;
  o.vessels = 200;
  o.radius_m = 500;
  o.centre_m = {1000, -2000};
  TrafficSimulator sim(o);
  double farthest = 0;
  for (double t = 1; t <= 1800; t += 1) {
    sim.Until(t);
    if (t < 1700) continue;
    for (std::size_t i = 0; i < sim.vessels(); ++i) {
      farthest = std::max(farthest, (sim.PositionAt(i, t) - o.centre_m).norm());
    }
  }
  // A leg lasts at most 90 s: at 12 m/s a vessel overshoots the circle by at most about 1.1 km
  // before it turns back in.
  CHECK(farthest > 400);
  CHECK(farthest < o.radius_m + 12 * 90 * 1.1);
}
