#pragma once
// Any controller in closed loop with a design model, the fast stand-in for the
// engine that the GA tunes on (GA-LQR's LQG through lqg_training_cost, and
// GA-SMC). The plant is DesignModel z(k+1) = A z + Bu u + Br r
// at the control period: the design basis's car (controllers/model/design_basis.h,
// the identified model or the analytic one) with the actuator lag; its sensors
// y = C z + Du u are read as the host delivers them (controllers/sensor_chain.h:
// the NoiseModel's inclinometer coupling and low-passes), with white noise of
// its densities (RMS = density * sqrt(1 / (2 dt)) per sample), the force sensors read the
// applied forces (the lag states), and the commands are held in the force limit.
// Cost, as GA-LQR's:  J = rms(x_c'') * (1 + 10 * sum_k sum_i ((|u_i| - u_max,i)_+ / u_max,i)^2 / N)
// over the record after warmup_s.

#include <Eigen/Dense>
#include <array>
#include <cstdint>

#include "controllers/controller.h"
#include "controllers/laws/lqg_controller.h"
#include "controllers/model/control_design_model.h"

namespace elevsim {

// R: the rail at the rollers, samples x 8 ([x_r1..4 (m), v_r1..4 (m/s)]) at dm.dt.
// Returns J (m/s^2); +infinity when the car leaves 1 m or a value is not finite.
// The controller is reset first.
double controller_training_cost(const DesignModel& dm, const std::array<double, kShoes>& u_max, Controller& c,
                                const NoiseModel& noise, const Eigen::MatrixXd& R, uint64_t noise_seed,
                                double warmup_s);

}  // namespace elevsim
