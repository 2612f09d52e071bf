#include "controllers/controller_registry.h"

#include <stdexcept>

#include "controllers/control_design_model.h"
#include "controllers/excitation_controller.h"
#include "controllers/im_smc_controller.h"
#include "controllers/passive_controller.h"

namespace elevsim {

std::vector<std::string> controller_names() {
  return {"passive", "lqg", "ga-lqr", "im-smc", "im-smc-map", "lqr-oracle", "prbs", "multisine"};
}

bool is_im_smc(const std::string& name) { return name == "im-smc" || name == "im-smc-map"; }

std::string controller_help() {
  return "guide-shoe controller:\n"
         "  passive     no active force (the paper's passive car)\n"
         "  lqg         LQR with a Kalman filter from the car's sensors, hand weights\n"
         "  ga-lqr      the same with weights tuned by a genetic algorithm (paper section 7)\n"
         "  im-smc      sliding-mode control on an identified model (paper section 4)\n"
         "  im-smc-map  the same with the rail at the rollers from a rail map recorded on an earlier run, as a\n"
         "              known input (--rail-map-shift, --rail-map-error)\n"
         "  lqr-oracle  full-state LQR reading the engine's true state: a reference, not a real controller\n"
         "  prbs, multisine  open-loop excitation of the actuators (+-100 N), to record an identification experiment";
}

std::unique_ptr<Controller> make_controller(const std::string& name, const CarParameters& p,
                                            const ControllerSetup& s) {
  if (name == "passive") return std::make_unique<PassiveController>();
  if (name == "prbs" || name == "multisine")
    return std::make_unique<ExcitationController>(
        name == "prbs" ? ExcitationController::Kind::Prbs : ExcitationController::Kind::Multisine, 100.0, s.seed);
  if (name == "lqg" || name == "ga-lqr" || name == "lqr-oracle") {
    const DesignModel dm = analytic_design_model(p, s.control_period_s, s.actuator_lag_s);
    return std::make_unique<LqgController>(dm, p, s.lqr, s.noise, name == "lqr-oracle", name);
  }
  if (is_im_smc(name)) {
    if (!s.identified) throw std::invalid_argument(name + " needs an identified model");
    ImSmcOptions o = s.smc;
    o.rail_map = name == "im-smc-map";
    return std::make_unique<ImSmcController>(*s.identified, s.identified_outputs, p, s.control_period_s,
                                             s.actuator_lag_s, s.noise, o);
  }
  throw std::invalid_argument("unknown controller '" + name + "'");
}

}  // namespace elevsim
