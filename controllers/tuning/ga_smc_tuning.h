#pragma once
// GA-SMC: IM-SMC's law parameters tuned by the same genetic algorithm, budget
// and training record as GA-LQR's weights (controllers/tuning/ga_search), so that the
// two model-based controllers get the same chance. The decision vector is
// log10 of lambda_x, lambda_theta (1/s, Eqs. 17-18), q (1/s), eta (m/s^2,
// Eq. 19), delta (m/s, Eq. 19) and mu, and the horizon N (steps, rounded);
// the cost is controller_training_cost (controllers/tuning/training_loop.h): the
// law on its identified model, in closed loop with the design basis's model
// (controllers/model/design_basis.h: that identified model, or the analytic car).

#include <Eigen/Dense>
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "controllers/controller.h"
#include "controllers/laws/im_smc_controller.h"
#include "controllers/laws/lqg_controller.h"
#include "controllers/model/control_design_model.h"
#include "controllers/tuning/ga_search.h"
#include "controllers/tuning/tuned_part.h"

namespace elevsim {

// one tuned parameter: its --smc key and its search range
struct SmcTunedParameter {
  std::string key;
  double lo, hi;  // bounds of the decision variable (log10 of the value, or the value for a count)
  bool log10;     // the decision variable is log10 of the value
};
// lambda_x, lambda_theta, q, eta, delta, mu, horizon
const std::vector<SmcTunedParameter>& smc_tuned_parameters();

// tuned: the hand options with the tuned parameters
using SmcTuningResult = GaTuned<ImSmcOptions>;

// make: the IM-SMC controller for a set of options (on its identified model);
// a throw counts as a law that cannot be built (cost +infinity)
using SmcFactory = std::function<std::unique_ptr<Controller>(const ImSmcOptions&)>;

double smc_training_cost(const SmcFactory& make, const ImSmcOptions& o, const DesignModel& dm,
                         const std::array<double, kShoes>& u_max, const NoiseModel& noise, const Eigen::MatrixXd& R,
                         uint64_t noise_seed, double warmup_s);

SmcTuningResult tune_smc_parameters(const SmcFactory& make, const ImSmcOptions& hand, const DesignModel& dm,
                                    const std::array<double, kShoes>& u_max, const NoiseModel& noise,
                                    const Eigen::MatrixXd& R, const GaOptions& opt);

// ga-smc's tuned part: IM-SMC's parameters tuned on the design basis with its
// law on the setup's identified model (adaptation off: the law tuned for the
// car it is identified on), or read from a ga_smc_parameters.json
// ("format": "elevsim-smc-parameters-1", the keys of smc_tuned_parameters()
// in the units of --smc; the setup's hand options fill the rest)
const TunedPart& ga_smc_parameters_part();
nlohmann::json smc_parameters_json(const ImSmcOptions& o);
// the file's parameters set on `hand`; the other options stay
ImSmcOptions load_smc_parameters(const std::string& file, ImSmcOptions hand);

}  // namespace elevsim
