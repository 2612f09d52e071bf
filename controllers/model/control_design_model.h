#pragma once
// The discrete models the control laws are designed on (paper section 7: the
// analytic model discretised at the control rate), with what the controller
// knows about its hardware:
//   - a first-order actuator lag per guide shoe: f' = (u - f) / tau, so the
//     design state is z = [X; f] (X in the paper's order, f the applied forces);
//   - the car's sensors as the measured output y (sensor_names()).
// z(k+1) = A z + Bu u + Br r,   y = C z + Du u,   perf = Cp z + Dp u

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "controllers/identification/model_resampling.h"
#include "controllers/instrumentation.h"
#include "controllers/model/car_parameters.h"
#include "controllers/model/discretization.h"

namespace elevsim {

inline constexpr double kGravity = 9.81;  // m/s^2, as the engine model's <option gravity>

// y = [a_com, a_floor (body-fixed accelerometers, m/s^2; they also read -g theta),
//      theta (rad), theta' (rad/s), gap_1..gap_4 (m, x_i - x_c - h_i theta)]
const std::vector<std::string>& sensor_names();
inline constexpr int kSensors = 8;
// one sample's noise standard deviation of each of those rows at the sample
// period dt: density * sqrt(fc / 2) with fc = 1 / dt (white noise of the
// density, band-limited to Nyquist), as the host adds it
Eigen::VectorXd sample_noise_sd(const SensorDensities& d, double dt);

// performance outputs weighted by the LQR: [x_c'', x_c', x_c, theta'', theta', theta]
inline constexpr int kPerformance = 6;

struct DesignModel {
  Eigen::MatrixXd A, Bu, Br;  // nz x nz, nz x 4, nz x 8
  Eigen::MatrixXd C, Du;      // measured outputs
  Eigen::MatrixXd Cp, Dp;     // performance outputs
  // the rail's feedthrough into the measured and the performance outputs (rows
  // x 8, [x_r; v_r]): none on the analytic car, whose rail acts on the rollers
  // alone (left empty); an identified model's own state folds the rail's rate
  // in, so its outputs see x_r directly and its rate rows v_r
  Eigen::MatrixXd Dr, Dpr;
  int plant_states = 12;        // X; states beyond are the lag states f
  bool analytic_states = true;  // X is the analytic car's state (paper order); false: an identified model's own
  double dt = 0;                // control period (s)
  double lag_s = 0;
  int states() const { return static_cast<int>(A.rows()); }
};

// continuous model with the lag appended, discretised by zero-order hold at dt
// (inputs u and r held over a period)
DesignModel analytic_design_model(const CarParameters& p, double dt, double lag_s);

// What the model-based controllers (LQG, GA-LQR) are designed on
// (--design-model): the analytic model, or the model identified on the car,
// the paper's setting, which IM-SMC is always designed on.
enum class DesignBasis { Analytic, Identified };
const char* design_basis_name(DesignBasis b);  // "analytic", "identified"

// The same design model from an identified model, continuous and with
// point-sampled outputs (to_continuous, with_point_sampled_outputs): inputs
// u1..u4, xr1..xr4; outputs named `outputs`, which must hold x_c, theta, a_com
// (x_c'', the lateral acceleration), theta_ddot and gap1..gap4. Its rows:
//   a_com, a_floor sensors: x_c'' - g theta and x_c'' + h_f theta'' - g theta (body-fixed);
//   theta' (rate gyro) and x_c': d/dt (C x) = C Ac x (+ C Bu u, the applied force);
//   performance: [x_c'', x_c', x_c, theta'', theta', theta].
// The identified model takes the rail as x_r alone (its rate is in the
// dynamics), so Br's v_r columns are zero, and its outputs' rail feedthrough
// D_x is kept in Dr and Dpr: d/dt (C x + D_x x_r) = C Ac x + C Bu u + C Br x_r + D_x v_r.
// Throws std::invalid_argument naming a missing output.
DesignModel identified_design_model(const ContinuousModel& cm, const std::vector<std::string>& outputs,
                                    const CarParameters& p, double dt, double lag_s);

// x' = Ac x + Bu u + Br r, y = C x + Du u with the lag f' = (u - f) / tau
// appended in continuous time (state [x; f], the plant driven by f), discretised
// by zero-order hold of u and r at dt. lag_s = 0: no lag state.
struct LagModel {
  Eigen::MatrixXd A, Bu, Br, C, Du;
};
LagModel discretize_with_lag(const Eigen::MatrixXd& Ac, const Eigen::MatrixXd& Bu, const Eigen::MatrixXd& Br,
                             const Eigen::MatrixXd& C, const Eigen::MatrixXd& Du, double dt, double lag_s);

}  // namespace elevsim
