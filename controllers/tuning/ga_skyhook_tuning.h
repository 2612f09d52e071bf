#pragma once
// GA-skyhook: skyhook's gains tuned by the genetic algorithm, budget, training
// record and closed loop that tune GA-LQR's weights and GA-SMC's parameters
// (controllers/tuning/ga_search, controllers/tuning/training_loop), so that the industry's
// baseline gets the chance the model-based controllers get. The decision
// vector is log10 of the tuned gains of skyhook_gains() (c_x, c_theta, tau);
// the cost is controller_training_cost: the skyhook law in closed loop with the
// analytic design model, J = rms(x_c'') (1 + 10 mean excess^2).

#include <Eigen/Dense>
#include <array>
#include <cstdint>

#include "controllers/laws/lqg_controller.h"
#include "controllers/laws/skyhook_controller.h"
#include "controllers/model/control_design_model.h"
#include "controllers/tuning/ga_search.h"
#include "controllers/tuning/tuned_part.h"

namespace elevsim {

// tuned: the hand options with the tuned gains
using SkyhookTuningResult = GaTuned<SkyhookOptions>;

// J of skyhook with these options on the design model dm (the car p at dm.dt);
// +infinity for options it cannot be built with
double skyhook_training_cost(const SkyhookOptions& o, const CarParameters& p, const DesignModel& dm,
                             const NoiseModel& noise, const Eigen::MatrixXd& R, uint64_t noise_seed, double warmup_s);

// the GA from `hand` (in its first generation); the noise seed is GA-LQR's, opt.seed + 101
SkyhookTuningResult tune_skyhook_gains(const SkyhookOptions& hand, const CarParameters& p, const DesignModel& dm,
                                       const NoiseModel& noise, const Eigen::MatrixXd& R, const GaOptions& opt);

// ga-skyhook's tuned part: skyhook's gains tuned on the analytic car whatever
// the design basis, or read from a ga_skyhook_gains.json
// ("format": "elevsim-skyhook-gains-1", every key of skyhook_gains() in its
// unit, "units" names them)
const TunedPart& ga_skyhook_gains_part();
nlohmann::json skyhook_gains_json(const SkyhookOptions& o);
// the file's gains set on `hand`; the other options stay
SkyhookOptions load_skyhook_gains(const std::string& file, SkyhookOptions hand);

}  // namespace elevsim
