#pragma once
// Identified-model sliding-mode control, IM-SMC (paper section 4, Eqs. 16-22),
// in discrete time at the control rate. See docs/control.md.
//
// Model: the identified model (inputs: applied forces u_1..u_4 and the rail at
// the rollers x_r1..x_r4; outputs including x_c and theta), resampled to the
// control period, with the known first-order actuator lag appended: z(k+1) =
// A z + B_u u + B_r r. The rail is not measured: it is the disturbance.
// State: a steady-state Kalman filter on that model from the sensors the car
// carries (tilt sensor, accelerometers at the centre of mass and the floor, the
// gap sensors when the model has them as outputs; the
// identified x_c is never measured), the rail taken as process noise.
// Sliding function (Eqs. 17-18): s = [x_c' + lambda_x x_c; rho (theta' + lambda_t theta)],
// velocities from the identified model's continuous form (d/dt C x = C Ac x),
// rho a length that puts both rows in m/s.
// Control (Eq. 19, quasi-sliding): the identified model's prediction over
// j = 1..N steps gives the equivalent control that brings s(k+j) to the reaching law
//   s(k+j) = (1 - q j dt) s(k) - eta j dt s(k) / (|s(k)| + delta)
// in least squares, with the virtual force and moment v = [F; M] held over the
// horizon and a small weight mu on v.
// Allocation: u = T v with T = G'(G G')^{-1}, G = [1 1 1 1; h_1 h_2 h_3 h_4] (the
// least-squares split of a force and a moment over the four shoes), then each
// u_i limited to its rating.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "controllers/car_body_estimator.h"
#include "controllers/car_parameters.h"
#include "controllers/controller.h"
#include "controllers/hankel_toeplitz_model.h"
#include "controllers/lqg_controller.h"
#include "controllers/model_resampling.h"

namespace elevsim {

struct ImSmcOptions {
  double lambda_x = 2.0;      // sliding-surface slope, translation (1/s)
  double lambda_theta = 2.0;  // sliding-surface slope, tilt (1/s)
  double q = 20.0;            // linear reaching rate (1/s)
  double eta = 2e-3;          // switching gain (m/s^2)
  double delta = 1e-4;        // boundary layer (m/s)
  int horizon = 2;            // prediction steps N of the equivalent control
  bool law_with_lag = true;   // predict with the actuator lag in the law's model
  bool rate_gyro = true;      // the observer also reads the tilt rate gyro (as LQG's Kalman filter does)
  bool block_mean_outputs = true;  // the model's outputs are block means (elevsim identify)
  double block_mean_subsample_s = 0.001;  // the period of the samples each block mean averages (s)
  double mu = 1e-3;           // weight on the virtual input, relative to the prediction's gain
  double rho_m = 1.5;         // length that scales the tilt row (m)
  // adaptation (--adapt on): the car's mass and inertia estimated online
  // (CarBodyEstimator); the law and its observer are those of the identified model
  // corrected for that load (correct_for_load), interpolated from a grid of
  // designs made at construction
  bool adapt = false;
  double model_mass_kg = 0;      // m0: the car the identified model describes (kg)
  double model_inertia_kgm2 = 0; // I0 (kg m^2)
  double adapt_memory_s = 2;     // the estimator's memory (s)
  CarBodyEstimatorOptions estimator;  // its instrument (memory_s is set from adapt_memory_s)
  double adapt_warmup_s = 2;     // estimates are used from this time of the run on (s)
  double adapt_update_s = 0.05;  // the law is re-interpolated this often (s)
  // im-smc-map: the rail at the rollers from a rail map (Measurement::rail_map) as
  // a known input of the observer and of the equivalent control
  bool rail_map = false;
  // the part of the mapped rail's predicted effect on s the equivalent control
  // cancels: all of it (1) over-compensates with a two-step horizon and spends
  // the force budget (docs/control.md "Rail map")
  double map_feedforward = 0.25;
  // the controller's name in results; empty: im-smc (im-smc-map with a rail map)
  std::string name;
};

// the matrices of one design of the law (a model, its observer and its gains)
struct ImSmcLaw {
  Eigen::MatrixXd A, Bu, Br, Cm, Dm, Sigma, L, Kz, Kr;
  Eigen::Matrix2d Gi, Ge;
};

class ImSmcController final : public Controller {
 public:
  // identified: inputs u1..u4, xr1..xr4 (in that order); outputs named by output_names
  ImSmcController(const DiscreteStateSpace& identified, const std::vector<std::string>& output_names,
                  const CarParameters& p, double control_period_s, double actuator_lag_s, const NoiseModel& noise,
                  const ImSmcOptions& opt = {});
  std::string name() const override {
    return !opt_.name.empty() ? opt_.name : opt_.rail_map ? "im-smc-map" : "im-smc";
  }
  std::string sensors_used() const override;
  bool uses_rail_map() const override { return opt_.rail_map; }
  void reset() override;
  void compute(const Measurement& y, Forces& u) override;
  // with --adapt: the estimates m_c_estimate (kg) and I_c_estimate (kg m^2) as
  // columns; under "adaptation" the model car, the final estimates and the
  // final design ratios
  std::vector<DiagnosticColumn> diagnostic_columns() const override;
  std::string diagnostics_key() const override { return estimator_ ? "adaptation" : ""; }
  std::vector<DiagnosticValue> diagnostic_values() const override;

  // for tests: the closed-loop design model and the law's matrices
  const Eigen::MatrixXd& A() const { return A_; }
  const Eigen::MatrixXd& Bu() const { return Bu_; }
  const Eigen::MatrixXd& Br() const { return Br_; }
  const Eigen::MatrixXd& sliding() const { return Sigma_; }  // s = Sigma z
  // the law from a known state z (no observer): u = T (Gi s_des(Sigma z) - Kz z), unlimited
  Eigen::Vector4d law(const Eigen::VectorXd& z) const;
  const ImSmcOptions& options() const { return opt_; }
  // the adaptation's estimates (m_c, I_c); null without --adapt
  const CarBodyEstimator* estimator() const { return estimator_ ? &*estimator_ : nullptr; }
  // the load the law in use is designed for: m_c/m0 and I_c/I0 (1, 1 without
  // adaptation), each held in the grid's range [0.5, 2]
  const Eigen::Vector2d& design_ratio() const { return ratio_; }
  // the grid of load ratios the adaptive law interpolates between
  static const std::vector<double>& adaptation_grid();

 private:
  Eigen::Vector2d virtual_input(const Eigen::Vector2d& s, const Eigen::VectorXd& z) const;
  ImSmcLaw design(const ContinuousModel& cm, const std::vector<std::string>& output_names, const CarParameters& p,
                  double lag_s, const NoiseModel& noise);
  void use(const ImSmcLaw& law);
  void interpolate(double mass_ratio, double inertia_ratio);  // bilinear in log ratio

  ImSmcOptions opt_;
  double dt_;
  std::array<double, kShoes> u_max_{};
  double floor_height_;
  Eigen::MatrixXd A_, Bu_, Br_, Cm_, Dm_, Sigma_, L_, Kz_, Kr_, T_;
  Eigen::Matrix2d Gi_, Ge_;
  // the sensor that feeds each row of Cm_
  enum class Sensor { Tilt, AccelCom, TiltAccel, TiltRate, Gap1, Gap2, Gap3, Gap4 };
  std::vector<Sensor> measured_;
  std::optional<CarBodyEstimator> estimator_;
  std::vector<ImSmcLaw> grid_;  // adaptation: row-major over (mass ratio, inertia ratio)
  Eigen::Vector2d ratio_ = Eigen::Vector2d::Ones();
  long tick_ = 0;
  // preallocated
  Eigen::VectorXd z_, zpost_, ym_, e_, u_;
  Eigen::Vector2d v_, s_;
  Eigen::Vector4d r_ = Eigen::Vector4d::Zero();  // im-smc-map: the rail at the rollers from the map (m)
};

}  // namespace elevsim
