#include "common/vehicle/wind.hpp"

#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "common/core/angles.hpp"

namespace vfleet::vehicle {
namespace {

std::vector<Wind> SampleEvery(WindModel model, double step_s, double until_s) {
  std::vector<Wind> out;
  for (double t = 0.0; t <= until_s; t += step_s) {
    model.AdvanceTo(t);
    out.push_back(model.At(t));
  }
  return out;
}

GustParams SomeGusts(std::uint64_t seed) {
  GustParams g;
  g.speed_std_mps = 0.5;
  g.direction_std_rad = DegToRad(10.0);
  g.time_constant_s = 10.0;
  g.seed = seed;
  return g;
}

}  // namespace

TEST_CASE("a wind from the north blows toward the south (psi = from + pi)", "[wind]") {
  const Wind north{DegToRad(90.0), 3.0};
  CHECK(TowardRad(north) == Approx(-kPi / 2.0));
  const Eigen::Vector2d v = WindVelocity(north);
  CHECK(v.x() == Approx(0.0).margin(1e-12));
  CHECK(v.y() == Approx(-3.0));
}

TEST_CASE("wind velocity and (from, speed) convert both ways", "[wind]") {
  for (double from_deg : {-170.0, -90.0, 0.0, 30.0, 135.0, 180.0}) {
    const Wind w{WrapPi(DegToRad(from_deg)), 2.5};
    const Wind back = WindFromVelocity(WindVelocity(w));
    CHECK(back.speed_mps == Approx(2.5));
    CHECK(std::abs(WrapPi(back.from_rad - w.from_rad)) < 1e-12);
  }
}

TEST_CASE("without gusts the wind is the mean at every time", "[wind]") {
  WindModel model(Wind{1.0, 4.0});
  model.AdvanceTo(1000.0);
  CHECK_FALSE(model.gusty());
  CHECK(model.At(0.0).from_rad == 1.0);
  CHECK(model.At(777.7).speed_mps == 4.0);
}

TEST_CASE("gusts with the same seed are identical, with another seed different", "[wind]") {
  const Wind mean{DegToRad(90.0), 3.0};
  const auto a = SampleEvery(WindModel(mean, SomeGusts(7)), 0.1, 300.0);
  const auto b = SampleEvery(WindModel(mean, SomeGusts(7)), 0.1, 300.0);
  const auto c = SampleEvery(WindModel(mean, SomeGusts(8)), 0.1, 300.0);
  REQUIRE(a.size() == b.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].speed_mps == b[i].speed_mps);  // bit for bit
    CHECK(a[i].from_rad == b[i].from_rad);
    if (a[i].speed_mps != c[i].speed_mps) ++differing;
  }
  CHECK(differing > a.size() * 9 / 10);
}

TEST_CASE("the gusts seen at a time do not depend on how time was stepped", "[wind]") {
  // The models advance the wind once per integration step; a different step must not give a
  // different wind (otherwise halving the step would change the weather).
  const Wind mean{0.3, 3.0};
  WindModel fine(mean, SomeGusts(3));
  WindModel coarse(mean, SomeGusts(3));
  for (int k = 1; k <= 1200; ++k) {
    const double t = 0.05 * k;
    fine.AdvanceTo(t);
    if (k % 20 == 0) {
      coarse.AdvanceTo(t);
      CHECK(fine.At(t).speed_mps == coarse.At(t).speed_mps);
      CHECK(fine.At(t).from_rad == coarse.At(t).from_rad);
    }
  }
}

TEST_CASE("gust statistics match their documented standard deviations and mean", "[wind]") {
  // 20000 s is 2000 correlation times: the sample moments are within a few percent.
  const Wind mean{0.0, 5.0};
  WindModel model(mean, SomeGusts(11));
  double sum_s = 0.0, sum_s2 = 0.0, sum_d = 0.0, sum_d2 = 0.0;
  int n = 0;
  for (double t = 0.0; t <= 20000.0; t += 1.0) {
    model.AdvanceTo(t);
    const Wind w = model.At(t);
    const double ds = w.speed_mps - mean.speed_mps;
    const double dd = WrapPi(w.from_rad - mean.from_rad);
    sum_s += ds;
    sum_s2 += ds * ds;
    sum_d += dd;
    sum_d2 += dd * dd;
    ++n;
  }
  const double std_s = std::sqrt(sum_s2 / n - (sum_s / n) * (sum_s / n));
  const double std_d = std::sqrt(sum_d2 / n - (sum_d / n) * (sum_d / n));
  CHECK(std::abs(sum_s / n) < 0.05);
  CHECK(std_s == Approx(0.5).epsilon(0.1));
  CHECK(std_d == Approx(DegToRad(10.0)).epsilon(0.1));
}

TEST_CASE("gusts decorrelate over their time constant", "[wind]") {
  // An OU process has autocorrelation exp(-lag / tau): about 0.37 at one time constant.
  WindModel model(Wind{0.0, 10.0}, SomeGusts(5));
  std::vector<double> s;
  for (double t = 0.0; t <= 40000.0; t += 1.0) {
    model.AdvanceTo(t);
    s.push_back(model.At(t).speed_mps - 10.0);
  }
  double c0 = 0.0, c10 = 0.0;
  for (std::size_t i = 0; i + 10 < s.size(); ++i) {
    c0 += s[i] * s[i];
    c10 += s[i] * s[i + 10];
  }
  CHECK(c10 / c0 == Approx(std::exp(-1.0)).margin(0.05));
}

TEST_CASE("the gusty wind never has a negative speed", "[wind]") {
  GustParams strong = SomeGusts(2);
  strong.speed_std_mps = 3.0;
  WindModel model(Wind{0.0, 1.0}, strong);
  double lowest = 1e9;
  for (double t = 0.0; t <= 2000.0; t += 0.5) {
    model.AdvanceTo(t);
    lowest = std::min(lowest, model.At(t).speed_mps);
  }
  CHECK(lowest == 0.0);  // clipped, and with these numbers often
}

TEST_CASE("invalid wind parameters are rejected with the field's name", "[wind]") {
  CHECK_THROWS_WITH(WindModel(Wind{0.0, -1.0}), Catch::Contains("speed_mps"));
  GustParams bad;
  bad.time_constant_s = 0.0;
  CHECK_THROWS_WITH(WindModel(Wind{0.0, 1.0}, bad), Catch::Contains("time_constant_s"));
}

}  // namespace vfleet::vehicle
