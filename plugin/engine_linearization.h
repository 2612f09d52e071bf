#pragma once
// The engine's own linearisation about rest: the discrete transition
// x(k+1) = A x(k) + B u(k) of one physics step, state x = [qpos (6); qvel (6)]
// in MuJoCo's joint order, u = ctrl (12).
//
// MuJoCo 2.2.2's mjd_transitionFD is exact for the Euler integrator but returns
// wrong velocity columns for RK4 (its skip-stage shortcut; measured: up to
// 1.3e-3 absolute in A against a plain central difference of mj_step, enough to
// shift the car-mode damping ratios by 5%). So linearize_engine() runs
// mjd_transitionFD on a copy of the model switched to Euler at a 20 times
// smaller timestep (semi-implicit Euler's O(zeta w h) error in the damping
// ratio is then below 0.1%), and step_jacobian_fd() differentiates the model's
// own integrator step directly.

#include <Eigen/Dense>

#include "plugin/engine_model.h"

namespace elevsim {

struct EngineLinearization {
  Eigen::MatrixXd A;   // 12 x 12
  Eigen::MatrixXd B;   // 12 x nu
  double dt;           // timestep of the transition (s)
  std::string method;  // how it was obtained
};

EngineLinearization linearize_engine(const EngineModel& engine, double eps = 1e-6);

// central finite difference of mj_step with the model's own integrator and
// timestep (no controller bound), state columns only
Eigen::MatrixXd step_jacobian_fd(const EngineModel& engine, double eps = 1e-6);

}  // namespace elevsim
