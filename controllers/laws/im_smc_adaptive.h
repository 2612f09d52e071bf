#pragma once
// Adaptive IM-SMC, im-smc-adaptive: the sliding-mode law of Eq. (19) whose
// identified model follows the car it runs on. The paper's Θ̂ of Eq. (19) is
// the model identified at commissioning; here the part of it a change of load
// moves, the car body's two rows of Eq. (1), is identified again online, the
// car's mass and inertia are read off it, and the law moves to the
// commissioned model corrected for that load (correct_for_load), interpolated
// on the grid of designs ImSmcController makes at construction.
// docs/control.md "The adaptive law, im-smc-adaptive".
//
// The identification (ImSmcOptions::adaptive_lifted):
//   0: the body rows alone, by recursive least squares with forgetting in
//      their integral form (CarBodyEstimator): the drawing's k1, c1 and the
//      rows' structure kept, the load's two scales identified;
//   1: the whole first block row of the lifted model (Eq. 11) again, free
//      (LiftedLoadEstimator). Closed-loop data make its force columns biased:
//      the law holds the net force to a few per cent of the spring and
//      actuator forces, and the gap sensors' noise is of that size.
// The forgetting factor is lambda = 1 - T / adaptive_memory_s (T: the
// regression's sample time).
//
// Safeguards, in the order they act at each update (every adapt_update_s):
//   - warm-up: nothing moves before adapt_warmup_s, while the regression fills;
//   - excitation: a window that does not excite the regression moves nothing:
//     the net force over the model car's mass, RMS over the memory (from the
//     RLS covariance; the moment over its inertia likewise), must reach
//     adaptive_min_excitation (1 mm/s^2 and 1 mrad/s^2). On straight rails the
//     law's response to its sensors' noise alone excites it to about 0.1 of that,
//     and an estimate from it wanders (1.45 x the mass after 8 s without this floor);
//   - bounded step: the design load moves toward the estimate by at most a
//     factor (1 + adaptive_max_step) per update in each ratio;
//   - fallback: an estimate outside the grid's range (ImSmcController::
//     adaptation_grid, 0.5..2 x the model car), or a window not excited for
//     longer than adaptive_fallback_s, sends the law back toward the
//     commissioned model {1, 1}, by the same bounded steps.
//
// compute() allocates nothing.

#include <array>
#include <memory>
#include <optional>

#include "controllers/controller.h"
#include "controllers/estimators/car_body_estimator.h"
#include "controllers/estimators/lifted_load_estimator.h"
#include "controllers/laws/im_smc_controller.h"

namespace elevsim {

class ImSmcAdaptiveController final : public Controller {
 public:
  // the same model, car and options as ImSmcController (smc.adapt and
  // smc.adapt_external are set here); smc.model_mass_kg and
  // smc.model_inertia_kgm2 name the car the model describes
  ImSmcAdaptiveController(const DiscreteStateSpace& identified, const std::vector<std::string>& output_names,
                          const CarParameters& p, double control_period_s, double actuator_lag_s,
                          const NoiseModel& noise, const ImSmcOptions& smc);
  std::string name() const override { return "im-smc-adaptive"; }
  std::string sensors_used() const override;
  void reset() override;
  void compute(const Measurement& y, Forces& u) override;
  // m_c_estimate (kg), I_c_estimate (kg m^2), and design_mass_ratio,
  // design_inertia_ratio: the load the law in use is designed for, over the model car
  std::vector<DiagnosticColumn> diagnostic_columns() const override;
  std::string diagnostics_key() const override { return "adaptation"; }
  std::vector<DiagnosticValue> diagnostic_values() const override;

  // the estimate (the load over the model car; {0, 0} while not positive), the
  // regression's excitation (m/s^2, rad/s^2: the estimator's excitation()), and
  // whether both reach adaptive_min_excitation
  LoadOverModel estimate() const;
  std::array<double, 2> excitation() const;
  bool excited() const;
  const LoadOverModel& design_load() const { return law_->design_load(); }
  const ImSmcOptions& options() const { return law_->options(); }
  double forgetting_factor() const;
  // updates at which the law moved toward the estimate, and toward the commissioned model
  long moves() const { return moves_; }
  long fallbacks() const { return fallbacks_; }

 private:
  std::unique_ptr<ImSmcController> law_;
  std::optional<CarBodyEstimator> body_;       // adaptive_lifted 0
  std::optional<LiftedLoadEstimator> lifted_;  // adaptive_lifted 1
  double dt_, m0_, I0_;
  long update_every_;  // ticks between updates (adapt_update_s)
  long tick_ = 0, moves_ = 0, fallbacks_ = 0;
  double unexcited_since_s_ = -1;  // when the window stopped exciting the regression; -1: it excites it
};

}  // namespace elevsim
