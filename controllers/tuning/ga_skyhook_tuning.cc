#include "controllers/tuning/ga_skyhook_tuning.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/input_error.h"
#include "controllers/controller_registry.h"
#include "controllers/json_file.h"
#include "controllers/laws/skyhook_gains.h"
#include "controllers/tuning/training_loop.h"

namespace elevsim {

namespace {

std::vector<const SkyhookGain*> tuned_gains() {
  std::vector<const SkyhookGain*> t;
  for (const SkyhookGain& k : skyhook_gains())
    if (k.tuned) t.push_back(&k);
  return t;
}

SkyhookOptions options_from(const std::vector<double>& x, SkyhookOptions o) {
  const auto t = tuned_gains();
  for (size_t i = 0; i < t.size(); ++i) o.*(t[i]->member) = std::pow(10.0, x[i]);
  return o;
}

std::vector<double> point_of(const SkyhookOptions& o) {
  const auto t = tuned_gains();
  std::vector<double> x(t.size());
  for (size_t i = 0; i < t.size(); ++i)
    x[i] = std::clamp(std::log10(std::max(o.*(t[i]->member), 1e-300)), t[i]->log10_lo, t[i]->log10_hi);
  return x;
}

}  // namespace

double skyhook_training_cost(const SkyhookOptions& o, const CarParameters& p, const DesignModel& dm,
                             const NoiseModel& noise, const Eigen::MatrixXd& R, uint64_t noise_seed, double warmup_s) {
  try {
    SkyhookController c(p, dm.dt, o, "ga-skyhook");
    return controller_training_cost(dm, p.u_max, c, noise, R, noise_seed, warmup_s);
  } catch (const std::invalid_argument&) {
    return std::numeric_limits<double>::infinity();
  }
}

SkyhookTuningResult tune_skyhook_gains(const SkyhookOptions& hand, const CarParameters& p, const DesignModel& dm,
                                       const NoiseModel& noise, const Eigen::MatrixXd& R, const GaOptions& opt) {
  std::vector<double> lo, hi;
  for (const SkyhookGain* k : tuned_gains()) {
    lo.push_back(k->log10_lo);
    hi.push_back(k->log10_hi);
  }
  // the noise seed of GA-LQR's training (tune_lqr_weights) and GA-SMC's
  const auto cost = [&](const std::vector<double>& x) {
    return skyhook_training_cost(options_from(x, hand), p, dm, noise, R, opt.seed + 101, opt.warmup_s);
  };
  return tuned_from<SkyhookOptions>(ga_search(cost, lo, hi, point_of(hand), opt, "elevsim skyhook gains"),
                                    [&](const std::vector<double>& x) { return options_from(x, hand); });
}

nlohmann::json skyhook_gains_json(const SkyhookOptions& o) {
  nlohmann::json k, units;
  for (const SkyhookGain& g : skyhook_gains()) {
    k[g.key] = o.*g.member;
    units[g.key] = g.unit;
  }
  return {{"format", "elevsim-skyhook-gains-1"}, {"gains", k}, {"units", units}};
}

SkyhookOptions load_skyhook_gains(const std::string& file, SkyhookOptions hand) {
  const nlohmann::json j = read_json_file(file);
  if (!j.is_object() || !j.contains("format") || !j["format"].is_string() ||
      j["format"].get<std::string>() != "elevsim-skyhook-gains-1" || !j.contains("gains") || !j["gains"].is_object())
    throw InputError(file + ": not a skyhook gains file (\"format\": \"elevsim-skyhook-gains-1\", \"gains\")");
  for (const SkyhookGain& g : skyhook_gains()) {
    if (!j["gains"].contains(g.key) || !j["gains"][g.key].is_number())
      throw InputError(file + ": gains." + g.key + " must be a number (" + g.unit + ")");
    const double v = j["gains"][g.key].get<double>();
    const std::string bad = g.check(v);
    if (!bad.empty()) throw InputError(file + ": gains." + g.key + " " + bad);
    hand.*g.member = v;
  }
  return hand;
}

const TunedPart& ga_skyhook_gains_part() {
  static const TunedPart part = [] {
    TunedPart t;
    t.key = "skyhook_gains";
    t.label = "GA-skyhook";
    t.flag = "--skyhook-gains";
    t.file_name = "ga_skyhook_gains.json";
    t.file_help =
        "ga-skyhook: skyhook gains file (ga_skyhook_gains.json: c_x N s/m, c_theta N m s/rad, tau_s s, tilt_tau_s s)";
    t.file_noun = "gains";
    t.training_key = "skyhook_training";
    t.hand_cost_key = "hand_gains_cost_m_s2";
    t.on_design_basis = false;  // the analytic car: skyhook has no model to be designed on
    t.tune = [](const TuningInputs& in, ControllerSetup& s) {
      const SkyhookTuningResult g =
          tune_skyhook_gains(s.hand.get<SkyhookOptions>(), in.car, in.model, s.noise, in.rail, in.ga);
      s.tuned.set(g.tuned);
      return TuningOutcome{g.evaluations, g.cost, g.initial_cost};
    };
    t.json = [](const ControllerSetup& s) { return skyhook_gains_json(s.tuned.get<SkyhookOptions>()); };
    t.load = [](const std::string& file, ControllerSetup& s) {
      s.tuned.set(load_skyhook_gains(file, s.hand.get<SkyhookOptions>()));
    };
    return t;
  }();
  return part;
}

}  // namespace elevsim
