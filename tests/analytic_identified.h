#pragma once
// The analytic car as an "identified" model, for tests of the controllers that
// take one: inputs u1..4, xr1..4 (the rail velocity enters as the derivative of
// x_r: c2 v_r is folded into a ZOH of x_r alone, which is what an identified model
// sees), outputs kOutputs, point samples.

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "controllers/estimators/load_correction.h"
#include "controllers/identification/hankel_toeplitz_model.h"
#include "controllers/identification/model_resampling.h"
#include "controllers/identification/realisation_coordinates.h"
#include "controllers/model/car_state_space.h"
#include "controllers/model/discretization.h"

namespace elevsim::test {

inline const std::vector<std::string> kOutputs = {"x_c",  "theta", "a_com", "theta_ddot",
                                                  "gap1", "gap2",  "gap3",  "gap4"};

inline DiscreteStateSpace analytic_as_identified(const CarParameters& p, double dt) {
  using O = Output;
  StateSpace c = make_state_space(p, {O::CarDisplacement, O::Tilt, O::CarAcceleration, O::TiltAcceleration, O::Shoe1,
                                      O::Shoe2, O::Shoe3, O::Shoe4});
  for (int i = 0; i < 4; ++i) c.C.row(4 + i) -= c.C.row(0) + p.h[i] * c.C.row(1);
  Eigen::MatrixXd B(kStates, 8);
  B << c.B_u, c.B_rail.leftCols(4);
  const ZohSystem z = discretize_zoh(c.A, B, dt);
  DiscreteStateSpace ss;
  ss.A = z.Ad;
  ss.B = z.Bd;
  ss.C = c.C;
  ss.D.resize(8, 8);
  ss.D << c.D_u, c.D_rail.leftCols(4);
  ss.dt = dt;
  return ss;
}

// the discrete analytic car with the rail as x_r alone: inputs u1..4, xr1..4
// (the state shift z' = z - G_v x_r folds [x_r; v_r] into B_r = A G_v + G_x,
// D_r = C G_v; exact), outputs `outputs`, zero-order hold at dt
inline DiscreteStateSpace analytic_taking_x_r(const CarParameters& p, const std::vector<Output>& outputs, double dt) {
  const StateSpace c = make_state_space(p, outputs);
  const Eigen::MatrixXd Gv = c.B_rail.rightCols(4);
  Eigen::MatrixXd B(kStates, 8), D(outputs.size(), 8);
  B << c.B_u, c.A * Gv + c.B_rail.leftCols(4);
  D << c.D_u, c.C * Gv + c.D_rail.leftCols(4);
  const ZohSystem z = discretize_zoh(c.A, B, dt);
  return {z.Ad, z.Bd, c.C, D, dt};
}

// the same model in other coordinates x' = S x, S = I + 0.3 N(0, 1) entries from `seed`
inline DiscreteStateSpace in_random_coordinates(const DiscreteStateSpace& m, uint64_t seed) {
  std::mt19937_64 g(seed);
  std::normal_distribution<double> nd(0, 1);
  Eigen::MatrixXd S = Eigen::MatrixXd::Identity(m.A.rows(), m.A.rows());
  for (int i = 0; i < S.rows(); ++i)
    for (int j = 0; j < S.cols(); ++j) S(i, j) += 0.3 * nd(g);
  const Eigen::MatrixXd Si = S.inverse();
  return {S * m.A * Si, S * m.B, m.C * Si, m.D, m.dt};
}

// The continuous analytic car as a model that takes the rail as x_r alone sees
// it: the state x_car - B_v x_r, so the rail's rate folds into the x_r columns
// (B_x + A B_v); inputs u1..4, xr1..4; outputs the ones without feedthrough,
// kDisplacementOutputs. What an identified model is compared with, entry by
// entry, in the car's coordinates (controllers/identification/realisation_coordinates.h).
inline const std::vector<std::string> kDisplacementOutputs = {"x_c", "theta", "gap1", "gap2", "gap3", "gap4"};
struct ContinuousCar {
  Eigen::MatrixXd A, B, C;
};
inline ContinuousCar analytic_car_taking_x_r(const CarParameters& p) {
  using O = Output;
  const StateSpace c = make_state_space(p, {O::CarDisplacement, O::Tilt, O::Shoe1, O::Shoe2, O::Shoe3, O::Shoe4});
  ContinuousCar car;
  car.A = c.A;
  car.B.resize(kStates, 8);
  car.B << c.B_u, c.B_rail.leftCols(4) + c.A * c.B_rail.rightCols(4);
  car.C = c.C;
  for (int i = 0; i < 4; ++i) car.C.row(2 + i) -= c.C.row(0) + p.h[i] * c.C.row(1);  // gap_i = x_i - x_c - h_i theta
  return car;
}

// an identified continuous model (inputs u1..4, xr1..4; outputs named by
// `outputs`, among them kDisplacementOutputs) against analytic_car_taking_x_r(p),
// entry by entry in the car's coordinates; throws std::invalid_argument naming
// a missing output, or compare_realisations' own
inline RealisationComparison compare_with_analytic_car(const ContinuousModel& cm,
                                                       const std::vector<std::string>& outputs,
                                                       const CarParameters& p) {
  const ContinuousCar car = analytic_car_taking_x_r(p);
  Eigen::MatrixXd C(kDisplacementOutputs.size(), cm.Ac.rows());
  for (size_t r = 0; r < kDisplacementOutputs.size(); ++r) {
    const auto it = std::find(outputs.begin(), outputs.end(), kDisplacementOutputs[r]);
    if (it == outputs.end())
      throw std::invalid_argument("the identified model has no output " + kDisplacementOutputs[r]);
    C.row(r) = cm.C.row(it - outputs.begin());
  }
  return compare_realisations(car.A, car.B, car.C, cm.Ac, cm.Bc, C, 2 * M_PI * 20);
}

// the forces' feedthrough into a_com and theta_ddot (rows, 2 x 4) of an
// identified continuous model and of the analytic car; throws
// std::invalid_argument naming an output the model lacks
struct ForceFeedthrough {
  Eigen::MatrixXd identified, car;
};
inline ForceFeedthrough force_feedthrough(const ContinuousModel& cm, const std::vector<std::string>& outputs,
                                          const CarParameters& p) {
  ForceFeedthrough f{Eigen::MatrixXd(2, 4),
                     make_state_space(p, {Output::CarAcceleration, Output::TiltAcceleration}).D_u};
  const char* names[2] = {"a_com", "theta_ddot"};
  for (int r = 0; r < 2; ++r) {
    const int i = name_index(outputs, names[r]);
    if (i < 0) throw std::invalid_argument(std::string("the identified model has no output ") + names[r]);
    f.identified.row(r) = cm.D.row(i).head(4);
  }
  return f;
}

// the analytic car in an identified model's own coordinates, continuous: the
// rail's rate folded into the state (z = x - B_v x_r), so that the outputs see
// x_r directly (D's rail columns C B_v) and x_r enters through B_x + A B_v;
// outputs kOutputs, the gaps relative to the car
inline ContinuousModel analytic_in_identified_coordinates(const CarParameters& p) {
  using O = Output;
  StateSpace c = make_state_space(p, {O::CarDisplacement, O::Tilt, O::CarAcceleration, O::TiltAcceleration, O::Shoe1,
                                      O::Shoe2, O::Shoe3, O::Shoe4});
  for (int i = 0; i < 4; ++i) c.C.row(4 + i) -= c.C.row(0) + p.h[i] * c.C.row(1);
  const Eigen::MatrixXd Bv = c.B_rail.rightCols(4);
  ContinuousModel cm;
  cm.Ac = c.A;
  cm.Bc.resize(kStates, 8);
  cm.Bc << c.B_u, c.B_rail.leftCols(4) + c.A * Bv;
  cm.C = c.C;
  cm.D.resize(8, 8);
  cm.D << c.D_u, c.D_rail.leftCols(4) + c.C * Bv;
  return cm;
}

// a rail at the four rollers, N samples at dt: white noise of 2e-4 m through
// two first-order 30 Hz filters, and its rate (columns x_r1..4, v_r1..4)
inline Eigen::MatrixXd filtered_rail(long N, double dt, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0, 1);
  const double a = std::exp(-2 * M_PI * 30 * dt);
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(N, 8);
  Eigen::Vector4d w1 = Eigen::Vector4d::Zero(), w2 = Eigen::Vector4d::Zero(), prev = Eigen::Vector4d::Zero();
  for (long k = 0; k < N; ++k) {
    for (int i = 0; i < 4; ++i) {
      w1(i) = a * w1(i) + (1 - a) * 2e-4 * n(rng);
      w2(i) = a * w2(i) + (1 - a) * w1(i);
    }
    R.row(k).head(4) = w2.transpose();
    R.row(k).tail(4) = ((w2 - prev) / dt).transpose();
    prev = w2;
  }
  return R;
}

}  // namespace elevsim::test
