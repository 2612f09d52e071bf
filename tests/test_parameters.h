#pragma once
// Table 2 of the paper, written out independently of models/car.xml so that the
// tests can check the model against it.

#include "controllers/model/car_parameters.h"

namespace elevsim::test {

inline CarParameters table2() {
  CarParameters p;
  p.m_c = 2000;
  p.I_c = 4048;
  p.m_r.fill(13);
  p.k1.fill(3e5);
  p.c1.fill(920);
  p.k2.fill(6.71e4);
  p.c2.fill(134);
  p.h = {2.0, -1.5, 2.0, -1.5};
  p.floor_height = -1.2;
  p.u_max.fill(300);
  return p;
}

}  // namespace elevsim::test
