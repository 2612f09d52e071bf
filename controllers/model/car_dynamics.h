#pragma once
// Second-order equations of motion of the 6-DOF car (paper Eqs. 2-3, re-derived):
//
//   M q'' + C q' + K q = K_r x_r + C_r v_r + B_u u
//
// q = [x_c, theta_c, x_1, x_2, x_3, x_4]  generalised coordinates (m, rad, m...)
// x_r, v_r  rail displacement (m) and velocity (m/s) at the four rollers
// u         guide-shoe actuator forces (N); u_i acts on the car in +x and on
//           shoe i in -x, as in the paper.
// See docs/model.md for the derivation and where it departs from the paper.

#include <Eigen/Dense>

#include "controllers/model/car_parameters.h"

namespace elevsim {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix64d = Eigen::Matrix<double, 6, 4>;

struct CarDynamics {
  Matrix6d M;     // mass matrix diag(m_c, I_c, m_1..m_4)
  Matrix6d C;     // damping matrix (N s/m, N s, N s/rad ...)
  Matrix6d K;     // stiffness matrix
  Matrix64d K_r;  // rail displacement input (N/m): k_2 on the shoe rows
  Matrix64d C_r;  // rail velocity input (N s/m): c_2 on the shoe rows
  Matrix64d B_u;  // actuator force input: [1..1; h_1..h_4; -I]
};

CarDynamics make_car_dynamics(const CarParameters& p);

}  // namespace elevsim
