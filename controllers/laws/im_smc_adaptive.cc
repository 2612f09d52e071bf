#include "controllers/laws/im_smc_adaptive.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace elevsim {

namespace {
ImSmcOptions with_external_adaptation(ImSmcOptions o) {
  o.adapt = true;
  o.adapt_external = true;
  o.name = "im-smc-adaptive";
  return o;
}

// one bounded step from `from` toward `to`: at most a factor (1 + step) either way
double step_toward(double from, double to, double step) { return std::clamp(to, from / (1 + step), from * (1 + step)); }
}  // namespace

ImSmcAdaptiveController::ImSmcAdaptiveController(const DiscreteStateSpace& identified,
                                                 const std::vector<std::string>& output_names, const CarParameters& p,
                                                 double dt, double lag_s, const NoiseModel& noise,
                                                 const ImSmcOptions& smc)
    : law_(std::make_unique<ImSmcController>(identified, output_names, p, dt, lag_s, noise,
                                             with_external_adaptation(smc))),
      dt_(dt),
      m0_(smc.model_mass_kg),
      I0_(smc.model_inertia_kgm2),
      update_every_(std::max(1L, std::lround(smc.adapt_update_s / dt))) {
  if (smc.adaptive_lifted) {
    LiftedLoadOptions lo;
    lo.memory_s = smc.adaptive_memory_s;
    lifted_.emplace(p, m0_, I0_, dt, lo);
  } else {
    CarBodyEstimatorOptions eo = smc.estimator;
    eo.memory_s = smc.adaptive_memory_s;
    body_.emplace(p, m0_, I0_, dt, eo);
  }
  reset();
}

std::string ImSmcAdaptiveController::sensors_used() const {
  return law_->sensors_used() +
         "; its online identification: actuator force sensors, gap sensors and the second accelerometer pair" +
         (body_ ? ", rate gyro and tilt sensor" : "");
}

void ImSmcAdaptiveController::reset() {
  law_->reset();  // the commissioned model, {1, 1}
  if (body_) body_->reset();
  if (lifted_) lifted_->reset();
  tick_ = moves_ = fallbacks_ = 0;
  unexcited_since_s_ = -1;
}

LoadOverModel ImSmcAdaptiveController::estimate() const {
  if (lifted_) return lifted_->load_over_model();
  const LoadOverModel l = body_->load_over_model();
  return body_->has_usable_estimate() ? l : LoadOverModel{0, 0};
}

std::array<double, 2> ImSmcAdaptiveController::excitation() const {
  return lifted_ ? lifted_->excitation() : body_->excitation();
}

bool ImSmcAdaptiveController::excited() const {
  const std::array<double, 2> e = excitation();
  const double floor = options().adaptive_min_excitation;
  return e[0] >= floor && e[1] >= floor;
}

double ImSmcAdaptiveController::forgetting_factor() const {
  return lifted_ ? lifted_->forgetting_factor() : 1 - dt_ / options().adaptive_memory_s;
}

void ImSmcAdaptiveController::compute(const Measurement& y, Forces& u) {
  law_->compute(y, u);
  if (body_) body_->update(y);
  if (lifted_) lifted_->update(y);
  ++tick_;
  const ImSmcOptions& o = options();
  const double t = tick_ * dt_;
  if (t < o.adapt_warmup_s || tick_ % update_every_ != 0) return;
  const std::vector<double>& grid = ImSmcController::adaptation_grid();
  const LoadOverModel est = estimate();
  const bool ex = excited();
  auto in_grid = [&grid](double r) { return r >= grid.front() && r <= grid.back(); };
  const bool credible = in_grid(est.mass) && in_grid(est.inertia);
  if (ex) unexcited_since_s_ = -1;
  if (!ex && unexcited_since_s_ < 0) unexcited_since_s_ = t;
  LoadOverModel target;
  if (ex && credible) {
    target = est;
    ++moves_;
  } else if (ex || t - unexcited_since_s_ > o.adaptive_fallback_s) {
    target = {1, 1};  // not credible, or not excited for too long: the commissioned model
    ++fallbacks_;
  } else {
    return;  // a window that does not excite the regression moves nothing
  }
  const LoadOverModel& now = law_->design_load();
  law_->use_load({step_toward(now.mass, target.mass, o.adaptive_max_step),
                  step_toward(now.inertia, target.inertia, o.adaptive_max_step)});
}

std::vector<DiagnosticColumn> ImSmcAdaptiveController::diagnostic_columns() const {
  const ImSmcController* law = law_.get();
  return {{"m_c_estimate", [this] { return m0_ * estimate().mass; }},
          {"I_c_estimate", [this] { return I0_ * estimate().inertia; }},
          {"excitation_force", [this] { return excitation()[0]; }},
          {"excitation_moment", [this] { return excitation()[1]; }},
          {"adaptation_excited", [this] { return excited() ? 1.0 : 0.0; }},
          {"design_mass_ratio", [law] { return law->design_load().mass; }},
          {"design_inertia_ratio", [law] { return law->design_load().inertia; }}};
}

std::vector<DiagnosticValue> ImSmcAdaptiveController::diagnostic_values() const {
  const LoadOverModel est = estimate();
  return {{"model_car_mass_kg", m0_},
          {"model_car_inertia_kgm2", I0_},
          {"final_mass_estimate_kg", m0_ * est.mass},
          {"final_inertia_estimate_kgm2", I0_ * est.inertia},
          {"final_design_mass_ratio", law_->design_load().mass},
          {"final_design_inertia_ratio", law_->design_load().inertia},
          {"law_moves", static_cast<double>(moves_)},
          {"fallbacks", static_cast<double>(fallbacks_)},
          {"forgetting_factor", forgetting_factor()}};
}

}  // namespace elevsim
