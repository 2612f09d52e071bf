#include "controllers/kinds/kind_parts.h"
#include "controllers/kinds/kinds.h"
#include "controllers/laws/lqg_controller.h"
#include "controllers/model/control_design_model.h"
#include "controllers/model/design_basis.h"
#include "controllers/tuning/ga_lqr_tuning.h"

namespace elevsim {

namespace {

// lqg, ga-lqr: on the setup's design basis; the oracle reads the engine's true
// state, so it stays on the analytic model, whose coordinates that state is in
std::unique_ptr<Controller> lqg(const std::string& name, bool oracle, const LqrWeights& weights, const CarParameters& p,
                                const ControllerSetup& s) {
  const DesignModel dm =
      oracle ? analytic_design_model(p, s.control_period_s, s.actuator_lag_s) : basis_design_model(p, s);
  return std::make_unique<LqgController>(dm, p, scaled_lqr_weights(weights, s), s.noise, oracle, name);
}

}  // namespace

LqrWeights scaled_lqr_weights(LqrWeights w, const ControllerSetup& s) {
  const double k = checked_effort_scale(s);
  w.r /= k * k;
  return w;
}

ControllerEntry lqg_kind() {
  ControllerEntry c = kind_entry("lqg", "LQR with a Kalman filter from the car's sensors, hand weights");
  c.uses_design_basis = c.in_benchmark = true;
  c.effort_knob = kLqrEffortKnob;
  c.make = [](const CarParameters& p, const ControllerSetup& s) {
    return lqg("lqg", false, s.hand.get<LqrWeights>(), p, s);
  };
  c.colour = "#56B4E9";
  return c;
}

ControllerEntry ga_lqr_kind() {
  ControllerEntry c = kind_entry("ga-lqr", "the same with weights tuned by a genetic algorithm (paper section 7)");
  c.uses_design_basis = c.in_benchmark = c.in_compare = true;
  c.tuned = &ga_lqr_weights_part();
  c.effort_knob = kLqrEffortKnob;
  c.make = [](const CarParameters& p, const ControllerSetup& s) {
    return lqg("ga-lqr", false, tuned_or_throw<LqrWeights>(s, "ga-lqr", "weights"), p, s);
  };
  c.colour = "#0072B2";
  return c;
}

ControllerEntry lqr_oracle_kind() {
  ControllerEntry c =
      kind_entry("lqr-oracle", "full-state LQR reading the engine's true state: a reference, not a real controller");
  c.reference_only = c.in_benchmark = true;
  c.effort_knob = kLqrEffortKnob;
  c.make = [](const CarParameters& p, const ControllerSetup& s) {
    return lqg("lqr-oracle", true, s.hand.get<LqrWeights>(), p, s);
  };
  c.colour = "#999999";
  return c;
}

}  // namespace elevsim
