#pragma once
// Time response of the analytic model to sampled inputs, by the exact
// first-order-hold discretisation (inputs linear between samples).

#include <Eigen/Dense>

#include "controllers/model/car_state_space.h"

namespace elevsim {

// inputs: one row per sample, columns [x_r1..4, v_r1..4, u_1..4] (m, m/s, N)
// returns one row per sample, columns = ss.outputs; starts from rest (X = 0)
Eigen::MatrixXd simulate_foh(const StateSpace& ss, const Eigen::MatrixXd& inputs, double dt);

}  // namespace elevsim
