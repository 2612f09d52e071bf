#pragma once
// The trips the tests drive: a travel H (m) at a rated speed V (m/s), at the
// shaft's usual limits (1 m/s^2, 1.5 m/s^3) unless given.

#include "plugin/trip_profile.h"

namespace elevsim::test {

inline TripSpec trip_spec(double height_m, double speed_mps, TripDirection direction = TripDirection::up,
                          double dwell_s = 0, double acceleration_mps2 = 1, double jerk_mps3 = 1.5) {
  TripSpec s;
  s.height_m = height_m;
  s.speed_mps = speed_mps;
  s.acceleration_mps2 = acceleration_mps2;
  s.jerk_mps3 = jerk_mps3;
  s.direction = direction;
  s.dwell_s = dwell_s;
  return s;
}

}  // namespace elevsim::test
