#pragma once
// A rail map learned on a trip from what the car measures: the gaps e_i, the
// tilt theta, the lateral accelerometer at the centre and the actuator forces
// u_i, through the analytic car (docs/model.md). Each roller's contact,
//   k_2 (x_ri - x_i) + c_2 (v_ri - x_i') = m_i x_i'' + k_1 e_i + c_1 e_i' + u_i,
// with x_i = x_c + h_i theta + e_i and x_c the accelerometer (corrected for
// g sin theta) integrated twice from rest, gives x_ri; registered at the
// roller's height z + h_i and averaged over the rollers of each rail on a grid.
// Pure C++: the shaft's truth never enters.

#include <array>
#include <vector>

#include "controllers/model/car_parameters.h"

namespace elevsim {

struct TripMeasurements {
  double dt = 0;                                  // sample time (s)
  std::vector<double> z, v_z;                     // car centre's height (m) and speed (m/s)
  std::vector<double> accel;                      // body-fixed lateral accelerometer at the centre (m/s^2)
  std::vector<double> theta;                      // tilt (rad)
  std::array<std::vector<double>, 4> gap, force;  // e_i (m), u_i (N)
};

struct RailMapEstimate {
  double s0 = 0, ds = 0;                    // grid: heights s0 + k ds (m)
  std::array<std::vector<double>, 2> rail;  // left, right (m); NaN where no roller passed
};

// samples where |v_z| < min_speed (the car standing, the rail fading in) are left out
RailMapEstimate estimate_rail_map(const TripMeasurements& m, const CarParameters& p, double ds = 0.01,
                                  double min_speed_mps = 0.2);

}  // namespace elevsim
