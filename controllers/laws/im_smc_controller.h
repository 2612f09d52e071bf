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
// identified x_c is never measured), the rail taken as process noise (and, with
// NoiseModel::rail_feedthrough, the default, as the same tick's sensor noise
// through the identified model's feedthrough D_x: their cross covariance, and
// the rail estimated from the innovation into the prediction, as LQG's). Each
// sensor is modelled as the host delivers it: the body-fixed accelerometer reads
// x_c'' - g theta, an inclinometer theta - x_c''/g (NoiseModel::response), each
// through its low-pass (controllers/estimators/sensor_observer.h), each with
// its own density. No two sensors are combined before the filter: a sum such as
// a_com + g theta_measured, which an inclinometer's coupling cancels, is not formed.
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

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "controllers/controller.h"
#include "controllers/estimators/car_body_estimator.h"
#include "controllers/estimators/load_over_model.h"
#include "controllers/identification/hankel_toeplitz_model.h"
#include "controllers/identification/model_resampling.h"
#include "controllers/laws/lqg_controller.h"
#include "controllers/model/car_parameters.h"

namespace elevsim {

struct ImSmcOptions {
  double lambda_x = 2.0;                  // sliding-surface slope, translation (1/s)
  double lambda_theta = 2.0;              // sliding-surface slope, tilt (1/s)
  double q = 20.0;                        // linear reaching rate (1/s)
  double eta = 2e-3;                      // switching gain (m/s^2)
  double delta = 1e-4;                    // boundary layer (m/s)
  int horizon = 2;                        // prediction steps N of the equivalent control
  bool law_with_lag = true;               // predict with the actuator lag in the law's model
  bool rate_gyro = true;                  // the observer also reads the tilt rate gyro (as LQG's Kalman filter does)
  bool block_mean_outputs = true;         // the model's outputs are block means (elevsim identify)
  double block_mean_subsample_s = 0.001;  // the period of the samples each block mean averages (s)
  double mu = 1e-3;                       // weight on the virtual input, relative to the prediction's gain
  double rho_m = 1.5;                     // length that scales the tilt row (m)
  // adaptation (--adapt on): the car's mass and inertia estimated online
  // (CarBodyEstimator); the law and its observer are those of the identified model
  // corrected for that load (correct_for_load), interpolated from a grid of
  // designs made at construction
  bool adapt = false;
  double model_mass_kg = 0;           // m0: the car the identified model describes (kg)
  double model_inertia_kgm2 = 0;      // I0 (kg m^2)
  double adapt_memory_s = 2;          // the estimator's memory (s)
  CarBodyEstimatorOptions estimator;  // its instrument (memory_s is set from adapt_memory_s)
  double adapt_warmup_s = 2;          // estimates are used from this time of the run on (s)
  double adapt_update_s = 0.05;       // the law is re-interpolated this often (s)
  // the grid of designs is made, but the load comes from outside (use_load:
  // im-smc-adaptive, controllers/laws/im_smc_adaptive.h), not from this law's CarBodyEstimator
  bool adapt_external = false;
  // im-smc-adaptive's identification and its safeguards
  double adaptive_memory_s = 8;           // the identification's memory (s)
  double adaptive_min_excitation = 1e-3;  // less excitation moves nothing (m/s^2 and rad/s^2, RMS)
  double adaptive_max_step = 0.02;        // the design load's largest relative step per update
  double adaptive_fallback_s = 2;         // not excited this long (s): back toward the commissioned model
  bool adaptive_lifted = false;           // identify the whole lifted model (Eq. 11), not the car body's rows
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
  Eigen::MatrixXd A, Bu, Br;  // the design model z(k+1) = A z + B_u u + B_r r (lag appended)
  // the observer's model: z with the sensors' low-pass states appended,
  // zeta(k+1) = Ao zeta + Buo u_k + Euo u_{k-1} + Bro r (SensorObserverModel)
  Eigen::MatrixXd Ao, Buo, Euo, Bro;
  Eigen::MatrixXd Cm, Dm;  // the measured outputs y_m = C_m zeta + D_m u_{k-1}, one row per MeasuredSensor
  Eigen::MatrixXd Sigma;   // the sliding function s = Sigma z (Eqs. 17-18), 2 x nz
  Eigen::MatrixXd L;       // the steady-state Kalman gain (rows of zeta x rows of C_m)
  Eigen::MatrixXd
      M;  // the rail's estimate from the innovation, into the prediction (NoiseModel::rail_feedthrough; else zero)
  Eigen::MatrixXd
      Dro;  // the rail's feedthrough into the rows (NoiseModel::rail_feedthrough; else zero): a mapped rail's is known
  Eigen::MatrixXd Kz, Kr;  // v from z (the equivalent control, Eq. 19) and from the mapped rail r (2 x nz, 2 x 4)
  Eigen::Matrix2d Gi, Ge;  // v from s (the linear reaching part) and from eta s / (|s| + delta)
};

class ImSmcController final : public Controller {
 public:
  // identified: inputs u1..u4, xr1..xr4 (in that order); outputs named by output_names
  ImSmcController(const DiscreteStateSpace& identified, const std::vector<std::string>& output_names,
                  const CarParameters& p, double control_period_s, double actuator_lag_s, const NoiseModel& noise,
                  const ImSmcOptions& opt = {});
  std::string name() const override { return !opt_.name.empty() ? opt_.name : opt_.rail_map ? "im-smc-map" : "im-smc"; }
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
  const Eigen::MatrixXd& A() const { return law_.A; }
  const Eigen::MatrixXd& Bu() const { return law_.Bu; }
  const Eigen::MatrixXd& Br() const { return law_.Br; }
  const Eigen::MatrixXd& sliding() const { return law_.Sigma; }  // s = Sigma z
  const Eigen::MatrixXd& allocation() const { return T_; }       // u = T v
  // the law from a known state z (no observer): u = T (Gi s_des(Sigma z) - Kz z), unlimited
  Eigen::Vector4d law(const Eigen::VectorXd& z) const;
  const ImSmcOptions& options() const { return opt_; }
  // the adaptation's estimates (m_c, I_c); null without --adapt
  const CarBodyEstimator* estimator() const { return estimator_ ? &*estimator_ : nullptr; }
  // the load the law in use is designed for ({1, 1} without adaptation), each
  // ratio held in the grid's range [0.5, 2]
  const LoadOverModel& design_load() const { return design_load_; }
  // the loads over the model car (m_c/m0, and I_c/I0) the adaptive law interpolates between
  static const std::vector<double>& adaptation_grid();
  // adapt_external: the law (and its observer's model, from the next tick on)
  // interpolated to this load, each ratio held in the grid's range; allocates nothing
  void use_load(const LoadOverModel& load);

  // the sensor that feeds a row of the observer's outputs C_m
  enum class Sensor { Tilt, AccelCom, TiltAccel, TiltRate, Gap };
  struct MeasuredSensor {
    Sensor sensor;
    int shoe = -1;          // Sensor::Gap: the gap sensor of shoe 0..3
    int model_output = -1;  // the identified model's output; -1: the rate gyro, a derivative of theta
    double noise_sd = 0;    // one sample's noise (m, rad, m/s^2, rad/s^2, rad/s)
    double corner_hz = 0;   // the sensor's low-pass (0: none)
    double offset_sd = 0;   // its offset's standard deviation (0: none; else a state of the observer)
  };

 private:
  // v = [F; M] of Eq. (19) from the sliding function's value s and the state z
  Eigen::Vector2d virtual_input(const Eigen::Vector2d& s, Eigen::Ref<const Eigen::VectorXd> z) const;
  ImSmcLaw design(const ContinuousModel& cm, const std::vector<std::string>& output_names, double lag_s,
                  const NoiseModel& noise) const;
  void interpolate(const LoadOverModel& load);  // bilinear in log ratio

  ImSmcOptions opt_;
  double dt_;
  std::array<double, kShoes> u_max_{};
  double floor_height_;
  Eigen::MatrixXd T_;                     // the allocation u = T v (4 x 2)
  std::vector<MeasuredSensor> measured_;  // the rows of C_m: the same for every design
  ImSmcLaw law_;                          // the law in use
  std::optional<CarBodyEstimator> estimator_;
  std::vector<ImSmcLaw> grid_;  // adaptation: row-major over (mass ratio, inertia ratio)
  LoadOverModel design_load_;
  long tick_ = 0;
  bool tilt_reads_acceleration_ = false;  // the tilt sensor is an inclinometer (NoiseModel::response)
  bool reads_previous_command_ = false;   // the observer's model reads u_{k-1} (Euo != 0)
  bool rail_feedthrough_ = false;         // NoiseModel::rail_feedthrough: the prediction adds M e_k
  // preallocated
  Eigen::VectorXd z_, zpost_, ym_, e_, u_, u_prev_;
  Eigen::Vector2d v_, s_;
  Eigen::Vector4d r_ = Eigen::Vector4d::Zero();  // im-smc-map: the rail at the rollers from the map (m)
};

// the sensors the observer reads, in the order of C_m's rows: the tilt, the
// accelerometers (when the model has a_com, theta_ddot as outputs), the rate gyro
// (opt.rate_gyro), the gaps (when the model has them); noise as one sample's
// standard deviation at the control period dt, each sensor's own density, and
// each one's low-pass corner (noise.response)
std::vector<ImSmcController::MeasuredSensor> im_smc_measured_sensors(const std::vector<std::string>& output_names,
                                                                     const ImSmcOptions& opt, const NoiseModel& noise,
                                                                     double floor_height, double dt);

}  // namespace elevsim
