#pragma once
// Online identification of the lifted model (Eqs. 6-11) inside the control
// callback: recursive least squares with forgetting on the first block row,
//
//   y(k) = Theta_1 f_p(k-p) + Xi_1 Y_p(k-p) + D f(k)          (Eq. 11, first row)
//
// with the inputs f = [u_1..u_4 (actuator force sensors), x_r1..x_r4 (the rail
// at the rollers, from a rail map)] and the outputs the car's sensors give,
// y = [theta (tilt sensor), x_c'' = a_com + g theta, theta'' = (a_floor -
// a_com)/h_floor]. x_c itself is not measured on a car, so it is not an output
// here. Samples are block means over `decimation` control ticks.
//
// It wraps another controller, whose forces it passes through unchanged: the
// identification watches any run (an excitation experiment, passive, or a
// closed loop). The rail is a known input only through the map: a controller
// without one would have an unmeasured input driving the outputs, which biases
// the regression (docs/identification.md, "Online").
//
// All storage is allocated at construction; compute() allocates nothing.

#include <Eigen/Dense>
#include <memory>

#include "controllers/controller.h"
#include "controllers/identification/lifted_regressor.h"
#include "controllers/identification/recursive_least_squares.h"

namespace elevsim {

struct OnlineIdentifierOptions {
  int p = 4;               // horizon of the lifted model (samples); p * 3 outputs >= the car's order 12
  int decimation = 5;      // one RLS sample per this many control ticks (block means): 5 ms at 1 kHz
  double memory_s = 2.5;   // forgetting: lambda = 1 - sample time / memory
  double initial_p = 1e4;  // P(0) = initial_p I, in the scaled channels below
  double max_trace = 1e6;
};

class OnlineIdentifier final : public Controller {
 public:
  static constexpr int kInputs = 8, kOutputs = 3;
  // the channels' nominal scales, so that P and the regression are well
  // conditioned: forces in 100 N, the rail in 1e-4 m; theta 1e-5 rad, x_c''
  // 1e-2 m/s^2, theta'' 1e-2 rad/s^2. theta() is in these units.
  static constexpr double kForceScale = 100, kRailScale = 1e-4;
  static constexpr double kOutputScale[kOutputs] = {1e-5, 1e-2, 1e-2};
  OnlineIdentifier(std::unique_ptr<Controller> inner, double control_period_s, double floor_height_m,
                   const OnlineIdentifierOptions& opt = {});
  std::string name() const override { return inner_->name(); }
  std::string sensors_used() const override;
  bool uses_truth() const override { return inner_->uses_truth(); }
  bool uses_rail_map() const override { return true; }
  void reset() override;
  void compute(const Measurement& y, Forces& u) override;
  // the watched controller's, then the a-priori one-step prediction errors
  // rls_error_theta (rad), rls_error_xddot_c (m/s^2), rls_error_theta_ddot (rad/s^2)
  std::vector<DiagnosticColumn> diagnostic_columns() const override;
  std::string diagnostics_key() const override { return inner_->diagnostics_key(); }
  std::vector<DiagnosticValue> diagnostic_values() const override { return inner_->diagnostic_values(); }

  Controller* inner() const { return inner_.get(); }
  const OnlineIdentifierOptions& options() const { return opt_; }
  double sample_time_s() const { return dt_; }
  double forgetting_factor() const { return 1 - dt_ / opt_.memory_s; }  // lambda
  // the last update's a-priori one-step prediction error, SI: [theta (rad),
  // x_c'' (m/s^2), theta'' (rad/s^2)]; zero until the first update
  const Eigen::Vector3d& prediction_error() const { return error_si_; }
  // updates so far, and the estimate (regressors x outputs, scaled channels)
  long updates() const { return updates_; }
  const Eigen::MatrixXd& theta() const { return rls_.theta(); }
  double covariance_trace() const { return rls_.covariance_trace(); }
  // the regressor's layout: [f(k-p) .. f(k-1), y(k-p) .. y(k-1), f(k)]
  int regressors() const { return opt_.p * (kInputs + kOutputs) + kInputs; }

 private:
  std::unique_ptr<Controller> inner_;
  OnlineIdentifierOptions opt_;
  double dt_, floor_height_;  // declared before rls_: its options come from dt_
  RecursiveLeastSquares rls_;
  // block-mean accumulators and the last p samples (scaled), newest last
  Eigen::Matrix<double, kInputs, 1> f_sum_;
  Eigen::Matrix<double, kOutputs, 1> y_sum_;
  int in_block_ = 0;
  LiftedRegressor window_;  // the last p samples, newest last
  long updates_ = 0;
  Eigen::Vector3d y_now_, error_si_;
};

}  // namespace elevsim
