// The jerk-limited trip profile against its closed forms, and its parser.
#include "plugin/trip_profile.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/test_trips.h"

namespace elevsim {
namespace {

TripSpec spec(double H, double V, double A, double J, TripDirection dir = TripDirection::up, double dwell = 0) {
  return test::trip_spec(H, V, dir, dwell, A, J);
}

struct Extremes {
  double v = 0, a = 0, jerk_fd = 0;  // largest |v|, |a|, |da/dt| by finite differences
  double travelled = 0;              // integral of |v| dt (trapezoid)
};

// sampled at dt, independently of the phase table
Extremes sample(const TripProfile& p, double dt = 1e-4) {
  Extremes e;
  TripState prev = p.at(0);
  for (double t = dt; t <= p.duration_s() + dt; t += dt) {
    const TripState s = p.at(t);
    e.v = std::max(e.v, std::abs(s.v));
    e.a = std::max(e.a, std::abs(s.a));
    e.jerk_fd = std::max(e.jerk_fd, std::abs(s.a - prev.a) / dt);
    e.travelled += 0.5 * (std::abs(s.v) + std::abs(prev.v)) * dt;
    prev = s;
  }
  return e;
}

TEST(TripProfile, FourHundredMetreTripMeetsItsLimitsWithinOnePercent) {
  const TripProfile p(spec(400, 10, 1, 1.5));
  const Extremes e = sample(p);
  EXPECT_NEAR(e.v, 10, 0.1);
  EXPECT_NEAR(e.a, 1, 0.01);
  EXPECT_NEAR(e.jerk_fd, 1.5, 0.015);
  EXPECT_LE(e.v, 10 * (1 + 1e-12));
  EXPECT_LE(e.a, 1 * (1 + 1e-12));
  // distance: the phase table's end, and the speed integrated
  EXPECT_NEAR(p.at(p.duration_s()).z, 400, 1e-9);
  EXPECT_NEAR(e.travelled, 400, 1e-3);
  // T = H / V + V / A + A / J
  EXPECT_NEAR(p.motion_time_s(), 400.0 / 10 + 10.0 / 1 + 1.0 / 1.5, 1e-9);
  EXPECT_TRUE(p.reaches_rated_speed());
  // constant speed from T_acc = V / A + A / J to T - T_acc
  const double t_acc = 10.0 + 1.0 / 1.5;
  EXPECT_NEAR(p.cruise_start_s(), t_acc, 1e-9);
  EXPECT_NEAR(p.cruise_end_s(), p.motion_time_s() - t_acc, 1e-9);
  EXPECT_NEAR(p.at(0.5 * (p.cruise_start_s() + p.cruise_end_s())).v, 10, 1e-12);
  // at the start of cruise the car has covered V T_acc / 2
  EXPECT_NEAR(p.at(p.cruise_start_s()).z, 10 * t_acc / 2, 1e-9);
}

TEST(TripProfile, SpeedIsTheDerivativeOfHeightAndAccelerationOfSpeed) {
  const TripProfile p(spec(400, 10, 1, 1.5));
  const double h = 1e-5;
  for (double t = 0.05; t < p.duration_s(); t += 0.37) {
    EXPECT_NEAR((p.at(t + h).z - p.at(t - h).z) / (2 * h), p.at(t).v, 1e-6) << "t = " << t;
    EXPECT_NEAR((p.at(t + h).v - p.at(t - h).v) / (2 * h), p.at(t).a, 1e-5) << "t = " << t;
  }
}

TEST(TripProfile, ShortTripReachesTheAccelerationButNotTheSpeed) {
  const double H = 20, A = 1, J = 1.5;
  const TripProfile p(spec(H, 10, A, J));
  EXPECT_FALSE(p.reaches_rated_speed());
  // v_p solves v^2 / A + v A / J = H
  const double v = p.peak_speed_mps();
  EXPECT_NEAR(v * v / A + v * A / J, H, 1e-9);
  EXPECT_LT(v, 10);
  const Extremes e = sample(p);
  EXPECT_NEAR(e.v, v, 1e-6);
  EXPECT_NEAR(e.a, A, 1e-9);
  EXPECT_NEAR(p.at(p.duration_s()).z, H, 1e-9);
  EXPECT_NEAR(e.travelled, H, 1e-4);
  EXPECT_NEAR(p.motion_time_s(), H / v + v / A + A / J, 1e-9);
  EXPECT_NEAR(p.cruise_start_s(), p.cruise_end_s(), 1e-12);
}

TEST(TripProfile, VeryShortTripReachesNeitherSpeedNorAcceleration) {
  const double H = 0.5, J = 1.5;
  const TripProfile p(spec(H, 10, 1, J));
  // four jerk phases of t_j = (H / (2 J))^(1/3): T = 4 t_j, v_p = J t_j^2, a_p = J t_j
  const double tj = std::cbrt(H / (2 * J));
  EXPECT_NEAR(p.motion_time_s(), 4 * tj, 1e-12);
  EXPECT_NEAR(p.peak_speed_mps(), J * tj * tj, 1e-12);
  EXPECT_NEAR(p.peak_acceleration_mps2(), J * tj, 1e-12);
  EXPECT_LT(p.peak_acceleration_mps2(), 1);
  const Extremes e = sample(p, 1e-5);
  EXPECT_NEAR(e.a, J * tj, J * 1e-5);  // the peak is a corner, sampled every 1e-5 s
  EXPECT_NEAR(p.at(p.duration_s()).z, H, 1e-12);
  EXPECT_NEAR(e.travelled, H, 1e-6);
}

TEST(TripProfile, SlowCarCruisesWithoutReachingTheAccelerationLimit) {
  // V < A^2 / J: the acceleration peaks at sqrt(V J), T = H / V + 2 sqrt(V / J)
  const double H = 30, V = 0.5, J = 1.5;
  const TripProfile p(spec(H, V, 1, J));
  EXPECT_TRUE(p.reaches_rated_speed());
  EXPECT_NEAR(p.peak_acceleration_mps2(), std::sqrt(V * J), 1e-12);
  EXPECT_NEAR(p.motion_time_s(), H / V + 2 * std::sqrt(V / J), 1e-9);
  EXPECT_NEAR(p.at(p.duration_s()).z, H, 1e-9);
}

TEST(TripProfile, DownTripMirrorsTheUpTripAndDwellsAtTheLandings) {
  const TripProfile up(spec(100, 6, 0.9, 1.2, TripDirection::up, 2));
  const TripProfile down(spec(100, 6, 0.9, 1.2, TripDirection::down, 2));
  EXPECT_DOUBLE_EQ(up.duration_s(), down.duration_s());
  EXPECT_NEAR(up.duration_s(), 4 + 100.0 / 6 + 6 / 0.9 + 0.9 / 1.2, 1e-9);
  for (double t = 0; t <= up.duration_s(); t += 0.25) {
    const TripState u = up.at(t), d = down.at(t);
    EXPECT_NEAR(d.z, 100 - u.z, 1e-9);
    EXPECT_NEAR(d.v, -u.v, 1e-12);
    EXPECT_NEAR(d.a, -u.a, 1e-12);
  }
  EXPECT_EQ(up.at(1.0).v, 0);
  EXPECT_EQ(up.at(1.0).z, 0);
  EXPECT_EQ(down.at(1.0).z, 100);
  EXPECT_EQ(up.at(up.duration_s() - 1).z, 100);
  EXPECT_DOUBLE_EQ(up.motion_start_s(), 2);
  EXPECT_NEAR(up.motion_end_s(), up.duration_s() - 2, 1e-12);
}

TEST(TripSpec, ParsesEveryKey) {
  const TripSpec s = parse_trip_spec("height=400,speed=10,acceleration=1,jerk=1.5,direction=down,dwell=3");
  EXPECT_EQ(s.height_m, 400);
  EXPECT_EQ(s.speed_mps, 10);
  EXPECT_EQ(s.acceleration_mps2, 1);
  EXPECT_EQ(s.jerk_mps3, 1.5);
  EXPECT_EQ(s.direction, TripDirection::down);
  EXPECT_EQ(s.dwell_s, 3);
  EXPECT_EQ(parse_trip_spec("jerk=1,acceleration=1,speed=2,height=10").direction, TripDirection::up);
}

std::string parse_error(const std::string& text) {
  try {
    parse_trip_spec(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(TripSpec, ErrorsNameTheKeyAndItsUnit) {
  EXPECT_NE(parse_error("height=400,speed=10,acceleration=1").find("jerk=VALUE (m/s^3)"), std::string::npos);
  EXPECT_NE(parse_error("height=400,speed=ten,acceleration=1,jerk=1").find("speed=ten is not a number (m/s)"),
            std::string::npos);
  EXPECT_NE(parse_error("height=400,speed=10,acceleration=-1,jerk=1").find("acceleration=-1 must be positive (m/s^2)"),
            std::string::npos);
  EXPECT_NE(parse_error("height=400,speed=10,acceleration=1,jerk=1,dwell=-2").find("dwell=-2 must be non-negative (s)"),
            std::string::npos);
  EXPECT_NE(parse_error("height=400,speed=10,acceleration=1,jerk=1,direction=sideways").find("up or down"),
            std::string::npos);
  EXPECT_NE(parse_error("height=400,speed=10,acceleration=1,jerk=1,colour=red").find("unknown key 'colour'"),
            std::string::npos);
  EXPECT_NE(parse_error("height=400,speed=10,acceleration=1,jerk").find("'jerk' is not KEY=VALUE"), std::string::npos);
  EXPECT_NE(parse_error("height=nan,speed=10,acceleration=1,jerk=1").find("height=nan is not a number (m)"),
            std::string::npos);
  EXPECT_NE(parse_error("height=400,speed=1e-300,acceleration=1,jerk=1").find("outside 0.001..100 (m/s)"),
            std::string::npos);
  EXPECT_NE(parse_error("height=10000,speed=0.002,acceleration=1,jerk=1").find("at most 3600 s"), std::string::npos);
}

}  // namespace
}  // namespace elevsim
