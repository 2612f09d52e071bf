#pragma once
// A car's load over the car an identified model describes, the model car (mass
// m0, tilt inertia I0): {1, 1} is the model car, {2, 2} a car twice as heavy.
// The one convention of the adaptation: the estimate (CarBodyEstimator), the
// load correction (correct_for_load) and the adaptive law's grid (ImSmcController)
// all speak in it.

namespace elevsim {

struct LoadOverModel {
  double mass = 1;     // m_c / m0
  double inertia = 1;  // I_c / I0
};

}  // namespace elevsim
