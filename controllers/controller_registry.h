#pragma once
// The controllers elevsim knows by name (--controller NAME), and what each
// needs to be built: the control period, the actuator lag, the noise it
// assumes, LQR weights (tuned ones for ga-lqr) and, for im-smc, an identified
// model. Preparing those (tuning, identification) is done before, by the caller.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controllers/controller.h"
#include "controllers/hankel_toeplitz_model.h"
#include "controllers/im_smc_controller.h"
#include "controllers/lqg_controller.h"

namespace elevsim {

struct ControllerSetup {
  double control_period_s = 1e-3;
  double actuator_lag_s = 0.005;  // the actuator lag the design models assume (s)
  NoiseModel noise;
  LqrWeights lqr;                 // lqg, lqr-oracle; ga-lqr: the tuned weights
  std::optional<DiscreteStateSpace> identified;  // im-smc: the identified model (inputs u1..4, xr1..4)
  std::vector<std::string> identified_outputs;
  uint64_t seed = 1;              // prbs, multisine: the excitation's seed
  ImSmcOptions smc;               // im-smc: the law's parameters
};

std::vector<std::string> controller_names();
// im-smc and im-smc-map: the controllers built on an identified model
bool is_im_smc(const std::string& name);
// one line per controller: name, what it is, what it measures
std::string controller_help();
// throws std::invalid_argument for an unknown name or a setup it cannot use
std::unique_ptr<Controller> make_controller(const std::string& name, const CarParameters& p,
                                            const ControllerSetup& setup = {});

}  // namespace elevsim
