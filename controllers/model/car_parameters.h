#pragma once
// Physical parameters of the 6-DOF car model (paper Table 2), SI units.
// Filled from the compiled engine model (plugin/car_parameters_from_model.h),
// so the analytic model and the engine share one source of numbers.

#include <array>
#include <stdexcept>
#include <string>

namespace elevsim {

// Guide shoes are numbered as in the paper: 1 top-left, 2 bottom-left,
// 3 top-right, 4 bottom-right (left rail carries 1 and 2).
inline constexpr int kShoes = 4;

struct CarParameters {
  double m_c = 0;                    // car mass m_c (kg)
  double I_c = 0;                    // car tilt inertia I_c about its centre of mass (kg m^2)
  std::array<double, kShoes> m_r{};  // guide-shoe (roller) masses m_i (kg)
  std::array<double, kShoes> k1{};   // car-to-shoe stiffness k_1 (N/m)
  std::array<double, kShoes> c1{};   // car-to-shoe damping c_1 (N s/m)
  std::array<double, kShoes> k2{};   // roller-to-rail contact stiffness k_2 (N/m)
  std::array<double, kShoes> c2{};   // roller-to-rail contact damping c_2 (N s/m)
  // height h_i of shoe i above the car's centre of mass (m): +l_1 for the top
  // shoes, -l_2 for the bottom ones.
  std::array<double, kShoes> h{};
  double floor_height = 0;             // height of the floor accelerometer above the COM (m, negative)
  std::array<double, kShoes> u_max{};  // guide-shoe actuator force limit |u_i| <= u_max (N)

  double l1() const { return h[0]; }
  double l2() const { return -h[1]; }

  // Throws InvalidParameter naming the first non-physical value.
  void validate() const;
};

struct InvalidParameter : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

}  // namespace elevsim
