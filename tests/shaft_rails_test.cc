// The shaft's rails as a map over height, played back along a trip.
#include "plugin/shaft_rails.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/input_error.h"
#include "tests/scratch.h"
#include "tests/test_trips.h"

namespace elevsim {
namespace {

const std::array<double, 4> kH{2.0, -1.5, 2.0, -1.5};  // h_i of models/car.xml: l_1 = 2.0 m, l_2 = 1.5 m

std::shared_ptr<const ShaftRails> shaft(const std::string& spec, double H = 400, uint64_t seed = 3) {
  ShaftContext c;
  c.height_m = H;
  c.h = kH;
  c.seed = seed;
  return make_shaft_rails(spec, c);
}

TripProfile trip(double H, TripDirection dir, double V = 10, double dwell = 0) {
  return TripProfile(test::trip_spec(H, V, dir, dwell));
}

// the time at which a monotonic trip puts its centre at height z (bisection)
double time_at_height(const TripProfile& p, double z) {
  double lo = p.motion_start_s(), hi = p.motion_end_s();
  const bool up = p.spec().direction == TripDirection::up;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    ((p.at(mid).z < z) == up ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(ShaftRails, UpAndDownTripsOverTheSameShaftSeeTheSameRailAtTheSameHeight) {
  // each trip makes its shaft anew from the spec and the shaft's seed
  const HeightDrivenRail up(shaft("psd+joints"), trip(400, TripDirection::up));
  const HeightDrivenRail down(shaft("psd+joints"), trip(400, TripDirection::down));
  RailSample a, b;
  int compared = 0;
  for (double z = 3; z < 397; z += 1.37) {
    for (int i = 0; i < 4; ++i) {
      // roller i at shaft height z on either trip
      up.at(time_at_height(up.trip(), z - kH[i]), a);
      down.at(time_at_height(down.trip(), z - kH[i]), b);
      EXPECT_NEAR(a.x[i], b.x[i], 1e-12) << "roller " << i + 1 << " at z = " << z;
      EXPECT_GT(std::abs(a.x[i]), 0);
      ++compared;
    }
  }
  EXPECT_GT(compared, 1000);
  // the S-curve is symmetric: the down trip at T - t is where the up trip is at t,
  // moving the other way, so the rail velocity flips its sign
  const double T = up.trip().duration_s();
  for (double t = 0.5; t < T; t += 0.77) {
    up.at(t, a);
    down.at(T - t, b);
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(a.x[i], b.x[i], 1e-10) << "t = " << t;
      EXPECT_NEAR(a.v[i], -b.v[i], 1e-9) << "t = " << t;
    }
  }
}

TEST(ShaftRails, ShaftSeedAloneFixesTheRails) {
  const auto one = shaft("psd+joints", 100, 5), again = shaft("psd+joints", 100, 5),
             other = shaft("psd+joints", 100, 6);
  double x1, x2, x3, s;
  double diff = 0;
  for (double z = -1; z < 101; z += 0.1) {
    one->at(0, z, x1, s);
    again->at(0, z, x2, s);
    other->at(0, z, x3, s);
    EXPECT_EQ(x1, x2);
    diff = std::max(diff, std::abs(x1 - x3));
  }
  EXPECT_GT(diff, 1e-5);  // another shaft, other rails
}

TEST(ShaftRails, RailVelocityIsTheTimeDerivativeOfTheRailAtTheRoller) {
  // the dwell's fade-in included
  const HeightDrivenRail r(shaft("psd+joints", 100), trip(100, TripDirection::up, 6, 3));
  RailSample lo, mid, hi;
  const double dt = 1e-6;
  for (double t = 0.3; t < r.trip().duration_s(); t += 0.41) {
    r.at(t - dt, lo);
    r.at(t, mid);
    r.at(t + dt, hi);
    for (int i = 0; i < 4; ++i) {
      const double fd = (hi.x[i] - lo.x[i]) / (2 * dt);
      EXPECT_NEAR(mid.v[i], fd, 1e-6 * std::max(1.0, std::abs(fd)) + 1e-7) << "roller " << i + 1 << ", t = " << t;
    }
  }
}

TEST(ShaftRails, BottomRollerFollowsTheTopRollerByTheirSpacingOverTheSpeed) {
  const HeightDrivenRail r(shaft("psd+joints"), trip(400, TripDirection::up));
  const double lag = (2.0 + 1.5) / 10;  // (l_1 + l_2) / V at constant speed
  RailSample top, bottom;
  for (double t = r.trip().cruise_start_s(); t + lag < r.trip().cruise_end_s(); t += 1.1) {
    r.at(t, top);
    r.at(t + lag, bottom);
    EXPECT_NEAR(top.x[0], bottom.x[1], 1e-12);
    EXPECT_NEAR(top.x[2], bottom.x[3], 1e-12);
    EXPECT_GT(std::abs(top.x[0] - top.x[2]), 0);  // the two rails are independent
  }
}

TEST(ShaftRails, JointsAreEveryLengthAlongTheWholeShaft) {
  const auto s = shaft("joints:length=5");
  for (int r = 0; r < 2; ++r) {
    const auto& j = s->joints(r);
    ASSERT_GE(j.size(), 80u);
    EXPECT_LT(j.front(), -1.5 + 5);      // reaches the bottom roller at the bottom landing
    EXPECT_GT(j.back(), 400 + 2.0 - 5);  // and the top roller at the top landing
    for (size_t k = 1; k < j.size(); ++k) EXPECT_NEAR(j[k] - j[k - 1], 5, 1e-9);
  }
  EXPECT_TRUE(shaft("psd")->joints(0).empty());
}

std::string write(const std::string& name, const std::string& text) {
  const auto path = elevsim::test::scratch_root() / (name + "_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(path) << text;
  return path.string();
}

TEST(ShaftRails, CsvMapPutsItsFirstHeightAtTheBottomRollerOfACarAtTheBottomLanding) {
  // 10 m shaft: the rollers need 10 + 2.0 + 1.5 = 13.5 m of rail; left = height, right = -height
  std::string rows = "height,left,right\n";
  for (int k = 0; k <= 140; ++k) rows += std::to_string(100 + 0.1 * k) + "," + std::to_string(1e-5 * k) + ",0\n";
  const std::string file = write("elevsim_shaft_ok", rows);
  const auto s = shaft("csv:" + file, 10);
  const HeightDrivenRail r(s, trip(10, TripDirection::up, 2));
  RailSample at0;
  r.at(0, at0);
  EXPECT_NEAR(at0.x[1], 0, 1e-12);          // bottom roller at the first row
  EXPECT_NEAR(at0.x[0], 1e-5 * 35, 1e-12);  // top roller 3.5 m higher: row 35
  std::filesystem::remove(file);
}

TEST(ShaftRails, CsvMapShorterThanTheShaftIsRefused) {
  const std::string file = write("elevsim_shaft_short", "height,left,right\n0,0,0\n13,0,0\n");
  try {
    shaft("csv:" + file, 10);
    FAIL() << "a 13 m map in a 10 m shaft (13.5 m of rail) was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(file), std::string::npos) << m;
    EXPECT_NE(m.find("a shaft of 10 m needs 13.5 m"), std::string::npos) << m;
  }
  std::filesystem::remove(file);
}

TEST(ShaftRails, WhiteNoiseIsNotAMapAndIsRefused) {
  try {
    shaft("psd+white");
    FAIL();
  } catch (const InputError& e) {
    // the message names RailOptions' field; the command layer reads it as --rail
    EXPECT_EQ(e.field_text().rfind("{spec} white: white noise is a signal in time", 0), 0u) << e.field_text();
  }
  EXPECT_THROW(shaft("joints:length=-1"), InputError);
}

TEST(ShaftRails, DwellFadesTheRailInAndTheMotionStartsOnTheFullRail) {
  const HeightDrivenRail r(shaft("psd", 50), trip(50, TripDirection::up, 4, 2));
  double x, slope;
  r.rails().at(0, 2.0, x, slope);  // roller 1 of the car at the bottom landing
  RailSample s;
  r.at(0, s);
  EXPECT_EQ(s.x[0], 0);
  r.at(1, s);
  EXPECT_NEAR(s.x[0], 0.5 * x, 1e-15);  // w(dwell / 2) = 1/2
  r.at(2, s);
  EXPECT_NEAR(s.x[0], x, 1e-15);
  EXPECT_NEAR(s.v[0], 0, 1e-15);
}

TEST(ShaftRails, TripLongerThanTheShaftIsRefused) {
  EXPECT_THROW(HeightDrivenRail(shaft("psd", 50), trip(60, TripDirection::up)), std::invalid_argument);
}

}  // namespace
}  // namespace elevsim
