#pragma once
// The car's load read off a lifted model identified online: the Θ̂ of the
// adaptive law, im-smc-adaptive (docs/control.md "The adaptive law").
//
// The first block row of the lifted model (Eq. 11), identified by recursive
// least squares with forgetting on the sensors the car carries:
//
//   y(k) = sum_{j=1..p} [Theta_j f(k-j) + Xi_j y(k-j)] + D f(k)
//
// over block means of `decimation` control ticks, with
//   y = [a, theta'']: the second accelerometer pair (Measurement::a_com_2,
//       a_floor_2, whose noise the law does not act on), a = a_com_2 and
//       theta'' = (a_floor_2 - a_com_2) / h_floor;
//   f = [F, M, G_F, G_M, G_F(end), G_M(end)]: the actuators' net force
//       F = sum u_i and moment M = sum h_i u_i from their force sensors, the
//       gaps as the car body feels them, G_F = sum gap_i and G_M = sum h_i gap_i,
//       and those two at the block's last tick (point samples).
// The rail is not an input: the car body feels it only through the rollers'
// gaps, which are. So the body's two rows of Eq. (1),
//   m_c x_c'' = F + sum_i (k1 gap_i + c1 gap_i'),  I_c theta'' = M + sum_i h_i (...),
// lie in the regression (a block's mean gap rate is the difference of its and
// the last block's end samples over the block), and D's force columns are the
// car's inverse mass and inertia: D(a, F) = 1/m_c, D(theta'', M) = 1/I_c (the
// accelerometer's gravity reading -g theta does not move with this block's force).
//
// On closed-loop data this estimate is biased (docs/control.md "The adaptive
// law"): a good law holds the net force to a few per cent of the spring and
// actuator forces, F and sum k1 gap_i nearly cancel, and the gap sensors'
// noise, of the size of the net force, biases D(a, F) toward zero.
//
// The load over the model car (LoadOverModel) is then m_c/m0 = 1/(m0 D(a, F))
// and I_c/I0 = 1/(I0 D(theta'', M)).
//
// update() allocates nothing.

#include <Eigen/Dense>
#include <array>

#include "controllers/controller.h"
#include "controllers/estimators/load_over_model.h"
#include "controllers/identification/lifted_regressor.h"
#include "controllers/identification/recursive_least_squares.h"
#include "controllers/model/car_parameters.h"

namespace elevsim {

struct LiftedLoadOptions {
  int p = 2;               // the past blocks in the regression
  int decimation = 10;     // control ticks per block mean: 10 ms at 1 kHz
  double memory_s = 8;     // forgetting: lambda = 1 - block time / memory (s)
  double initial_p = 1e2;  // P(0) = initial_p I, in the scaled channels
};

class LiftedLoadEstimator {
 public:
  static constexpr int kInputs = 6, kOutputs = 2;
  // the channels' scales, so that P is well conditioned: forces 100 N, moments
  // 100 N m, gaps 1e-4 m (summed, and moments 1e-4 m m); accelerations 1e-2 m/s^2, rad/s^2
  static constexpr double kForceScale = 100, kGapScale = 1e-4, kAccelScale = 1e-2;
  // p: h_i and the floor accelerometer's height; model_mass_kg, model_inertia_kgm2: m0, I0
  LiftedLoadEstimator(const CarParameters& p, double model_mass_kg, double model_inertia_kgm2, double control_period_s,
                      const LiftedLoadOptions& opt = {});
  void reset();
  void update(const Measurement& y);  // one control tick

  // the load over the model car from D's force columns; {0, 0} while an entry is not positive
  LoadOverModel load_over_model() const;
  // how much D's two force entries are excited: the RMS over the memory of the
  // part of F (over m0, m/s^2) and of M (over I0, rad/s^2) the other regressors
  // do not explain, sqrt((1 - lambda) / P_DD); it falls when the forces fall away
  std::array<double, 2> excitation() const;
  double forgetting_factor() const { return 1 - dt_ / opt_.memory_s; }  // lambda
  // the regressor's layout: [f(k-p) .. f(k-1), y(k-p) .. y(k-1), f(k)]
  int regressors() const { return opt_.p * (kInputs + kOutputs) + kInputs; }

 private:
  LiftedLoadOptions opt_;
  std::array<double, kShoes> h_{};
  double floor_height_, m0_, I0_, dt_;
  RecursiveLeastSquares rls_;
  Eigen::Matrix<double, kInputs, 1> f_sum_;
  Eigen::Matrix<double, kOutputs, 1> y_sum_;
  int in_block_ = 0;
  LiftedRegressor window_;  // the last p samples, newest last
};

}  // namespace elevsim
