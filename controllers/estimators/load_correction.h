#pragma once
// An identified model of one car, corrected for another load.
//
// A change of load changes only the car body's mass m_c and inertia I_c, the
// left-hand sides of the car's two rows of Eq. (1); the rollers, k1, c1, k2, c2
// and h_i stay. A black-box model has no such rows, but one identified with the
// outputs x_c, theta and gap_1..gap_4 at order 12 can be put into physical
// coordinates: the positions q = [x_c, theta, x_1..x_4] (x_i = gap_i + x_c + h_i
// theta) and their rates, both read from the model,
//   q = P C_q x,  q' = P C_q Ac x,  T = [P C_q; P C_q Ac]  (12 x 12).
// There the car's accelerations are rows 6 and 7 of T (Ac x + Bc u); scaling them
// by rho_F = m0/m_c and rho_M = I0/I_c (the inverses of the load over the model
// car, LoadOverModel), S = diag(1, .., rho_F, rho_M, .., 1), gives
//   Ac' = T^{-1} S T Ac,   Bc' = T^{-1} S T Bc,
// and the acceleration outputs a_com = F/m_c and theta_ddot = M/I_c are scaled by
// rho_F and rho_M (F and M are functions of the gaps and forces, which the load
// does not change). For the analytic model this is exact (a test).

#include <array>
#include <string>
#include <vector>

#include "controllers/estimators/load_over_model.h"
#include "controllers/identification/model_resampling.h"

namespace elevsim {

// the index of `name` in `names`, or -1
int name_index(const std::vector<std::string>& names, const std::string& name);

// the model of the model car `cm` corrected to the car `load`; throws
// std::invalid_argument if the model lacks those outputs, is not of order 12, or
// its physical coordinates are singular
ContinuousModel correct_for_load(const ContinuousModel& cm, const std::vector<std::string>& outputs,
                                 const std::array<double, 4>& h, const LoadOverModel& load);

}  // namespace elevsim
