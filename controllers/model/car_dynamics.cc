#include "controllers/model/car_dynamics.h"

namespace elevsim {

CarDynamics make_car_dynamics(const CarParameters& p) {
  p.validate();
  CarDynamics d;
  d.M.setZero();
  d.C.setZero();
  d.K.setZero();
  d.K_r.setZero();
  d.C_r.setZero();
  d.B_u.setZero();

  d.M(0, 0) = p.m_c;
  d.M(1, 1) = p.I_c;
  for (int i = 0; i < kShoes; ++i) {
    const int r = 2 + i;  // row of shoe i
    d.M(r, r) = p.m_r[i];

    // spring i stretches by e_i = x_i - (x_c + h_i theta) (Eq. 1, small angle):
    // its potential k1 e_i^2 / 2 has the Hessian k1 a a^T with a = d e_i / d q.
    Eigen::Matrix<double, 6, 1> a = Eigen::Matrix<double, 6, 1>::Zero();
    a(0) = -1.0;
    a(1) = -p.h[i];
    a(r) = 1.0;
    d.K += p.k1[i] * a * a.transpose();
    d.C += p.c1[i] * a * a.transpose();

    // roller-to-rail contact: k2 (x_ri - x_i) + c2 (v_ri - x_i')
    d.K(r, r) += p.k2[i];
    d.C(r, r) += p.c2[i];
    d.K_r(r, i) = p.k2[i];
    d.C_r(r, i) = p.c2[i];

    // actuator i: +u_i on the car at height h_i, -u_i on shoe i
    d.B_u(0, i) = 1.0;
    d.B_u(1, i) = p.h[i];
    d.B_u(r, i) = -1.0;
  }
  return d;
}

}  // namespace elevsim
