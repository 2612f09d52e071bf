#pragma once
// GA-LQR (paper section 7): the LQR weights tuned by a genetic algorithm
// (pagmo2's sga, controllers/tuning/ga_search) on the fast model of the design basis
// (controllers/model/design_basis.h), the one its LQG is designed on. The decision vector is
// log10 of the six performance weights and of the force weight (LqrWeights).
// Fitness: RMS of the car's centre-of-mass acceleration of the LQG closed loop
// (Kalman filter, sensor noise, actuator lag, force limit) over a training
// rail record, plus a penalty for commands beyond the force limit:
//   J = rms(x_c'') (1 + 10 * mean((|u| - u_max)_+^2) / u_max^2 ... )  see .cc

#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <string>

#include "controllers/laws/lqg_controller.h"
#include "controllers/model/control_design_model.h"
#include "controllers/tuning/ga_search.h"
#include "controllers/tuning/tuned_part.h"

namespace elevsim {

// tuned: the best weights; initial_cost: the hand weights LqrWeights{}'s
using GaResult = GaTuned<LqrWeights>;

// closed-loop LQG on the design model over the rail record R (samples x 8, at
// dm.dt); returns J (m/s^2). Non-stabilising weights cost +infinity.
double lqg_training_cost(const DesignModel& dm, const std::array<double, kShoes>& u_max, const LqrWeights& w,
                         const NoiseModel& noise, const Eigen::MatrixXd& R, uint64_t noise_seed, double warmup_s);

GaResult tune_lqr_weights(const DesignModel& dm, const std::array<double, kShoes>& u_max, const NoiseModel& noise,
                          const Eigen::MatrixXd& R, const GaOptions& opt);

// ga-lqr's tuned part: the weights tuned on the design basis, or read from a
// ga_lqr_weights.json ("format": "elevsim-lqr-weights-1", "q" per performance
// output, "r"; "units" names their scales)
const TunedPart& ga_lqr_weights_part();
nlohmann::json lqr_weights_json(const LqrWeights& w);
// an InputError naming the file and the key for a bad file
LqrWeights load_lqr_weights(const std::string& file);

}  // namespace elevsim
