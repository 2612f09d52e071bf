#pragma once
// The model IM-SMC takes, from an identification a real car allows
// (elevsim identify --experiment parked|moving; docs/identification.md).
//
// Those experiments identify the actuator path alone: inputs u1..u4 (N), the
// outputs a car measures (theta, a_com = x_c'', theta_ddot, the gaps), no x_c
// and no rail input. IM-SMC needs both: x_c and theta in its sliding function
// (Eqs. 17-18), the rail's input matrix B_r as its observer's process noise.
// They are added here, and the identified actuator path is kept as it is:
//
//  - the rail columns and, by default, x_c come from the analytic model's structure (the rail acts
//    on each roller through its contact spring and damper, Eq. 1), carried
//    into the identified coordinates by the map T that takes the analytic
//    actuator path onto the identified one, fitted on the impulse responses
//    of the states over a horizon:
//      T = argmin sum_k |A^k B_u - T Aa^k Ba_u|^2,   B_r = T Ba_r,
//    and x_c's row C_x solves C_x T = e_xc (the analytic x_c) in least squares.
//    The analytic rail input [x_r; v_r] is turned into one of x_r alone by the
//    state shift z' = z - G_v x_r (Ba_r = Aa G_v + G_x, D_r = C G_v).
//    T is exact when the identified model is a realisation of the analytic
//    one; the relative residual of the fit says how far it is from that.
//  - x_c may instead be the double integral of the car acceleration
//    (XcFrom::AccelerationIntegral). A car on springs has an acceleration with
//    a double zero at s = 0 (x_c'' = s^2 x_c), so with the identified
//    continuous form (Ac, Bc) and a = C_a x + D_a u,  x_c = C_a Ac^-2 x (D = 0).
//    It needs no analytic model, but it is exact only when the identified path
//    has that double zero, which the data pin down poorly below the first mode;
//    the residual |C_x Bc| (a velocity that would jump with u) is reported.

#include <string>
#include <vector>

#include "controllers/identification/hankel_toeplitz_model.h"
#include "controllers/model/car_parameters.h"

namespace elevsim {

struct ModelCompletionOptions {
  double horizon_s = 2.0;  // impulse responses fitted for T (s)
  // x_c: the analytic model's x_c carried by T (C_x T = e_xc in least squares),
  // or the double integral of a_com (C_a Ac^-2); see the header comment
  enum class XcFrom { AnalyticStructure, AccelerationIntegral } x_c_from = XcFrom::AnalyticStructure;
  // the identified model's inputs and outputs are block means of record samples
  // this far apart (s; elevsim identify's 1 ms), or 0 for point samples: the
  // rows and the rail feedthrough the completion adds in point form are turned
  // into the block means' (model_resampling.h, block_mean_reading)
  double block_mean_subsample_s = 0;
};

struct CompletedModel {
  DiscreteStateSpace model;          // inputs u1..u4, xr1..xr4; outputs: x_c, then the identified ones
  std::vector<std::string> outputs;  // "x_c" first
  double rail_map_residual = 0;      // |K - T Ka| / |K|, K the stacked state impulse responses
  // |C_x Bc| / (|C_x Ac Bc| dt): a velocity that jumps with u, against the
  // acceleration over one sample; 0 when the acceleration has its double zero
  double x_c_direct_residual = 0;
};

// [B, A B, ..., A^(H-1) B]: the state impulse responses K of the map T above
Eigen::MatrixXd state_impulses(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, int H);

// T = argmin |Ki - T Ka| in least squares (Ka's rows scaled to unit norm for
// the solve: Ka^T T^T = Ki^T by a complete orthogonal decomposition) and the
// residual Ki - T Ka
struct StateMap {
  Eigen::MatrixXd T, residual;
};
StateMap fit_state_map(const Eigen::MatrixXd& Ki, const Eigen::MatrixXd& Ka);

// identified: inputs u1..u4 only; outputs named by `outputs`, among them
// "a_com" (the car acceleration x_c'', m/s^2) and "theta", never "x_c".
// p: the car the analytic structure is taken from. Throws std::invalid_argument
// naming what is missing.
CompletedModel complete_for_im_smc(const DiscreteStateSpace& identified, const std::vector<std::string>& outputs,
                                   const CarParameters& p, const ModelCompletionOptions& opt = {});

}  // namespace elevsim
