#include "controllers/tuning/ga_smc_tuning.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/input_error.h"
#include "controllers/controller_registry.h"
#include "controllers/json_file.h"
#include "controllers/laws/im_smc_parameters.h"
#include "controllers/tuning/training_loop.h"

namespace elevsim {

const std::vector<SmcTunedParameter>& smc_tuned_parameters() {
  // ranges around the hand values (lambda 2, q 20, eta 2e-3, delta 1e-4, mu 1e-3, N 2),
  // each one to three decades either side
  static const std::vector<SmcTunedParameter> t = {
      {"lambda_x", -1, 2, true}, {"lambda_theta", -1, 2, true}, {"q", -1, 3, true},       {"eta", -6, -1, true},
      {"delta", -6, -2, true},   {"mu", -6, 0, true},           {"horizon", 1, 8, false},
  };
  return t;
}

namespace {

ImSmcOptions options_from(const std::vector<double>& x, ImSmcOptions o) {
  const auto& t = smc_tuned_parameters();
  for (size_t i = 0; i < t.size(); ++i) {
    const double v = t[i].log10 ? std::pow(10.0, x[i]) : std::round(x[i]);
    im_smc_parameter(t[i].key).set(o, v);
  }
  return o;
}

std::vector<double> point_of(const ImSmcOptions& o) {
  const auto& t = smc_tuned_parameters();
  std::vector<double> x(t.size());
  for (size_t i = 0; i < t.size(); ++i) {
    const double v = im_smc_parameter(t[i].key).get(o);
    x[i] = std::clamp(t[i].log10 ? std::log10(std::max(v, 1e-300)) : v, t[i].lo, t[i].hi);
  }
  return x;
}

}  // namespace

double smc_training_cost(const SmcFactory& make, const ImSmcOptions& o, const DesignModel& dm,
                         const std::array<double, kShoes>& u_max, const NoiseModel& noise, const Eigen::MatrixXd& R,
                         uint64_t noise_seed, double warmup_s) {
  std::unique_ptr<Controller> c;
  try {
    c = make(o);
  } catch (const std::exception&) {
    return std::numeric_limits<double>::infinity();
  }
  return controller_training_cost(dm, u_max, *c, noise, R, noise_seed, warmup_s);
}

SmcTuningResult tune_smc_parameters(const SmcFactory& make, const ImSmcOptions& hand, const DesignModel& dm,
                                    const std::array<double, kShoes>& u_max, const NoiseModel& noise,
                                    const Eigen::MatrixXd& R, const GaOptions& opt) {
  const auto& t = smc_tuned_parameters();
  std::vector<double> lo, hi;
  for (const auto& p : t) {
    lo.push_back(p.lo);
    hi.push_back(p.hi);
  }
  // the noise seed of GA-LQR's training (tune_lqr_weights)
  const auto cost = [&](const std::vector<double>& x) {
    return smc_training_cost(make, options_from(x, hand), dm, u_max, noise, R, opt.seed + 101, opt.warmup_s);
  };
  return tuned_from<ImSmcOptions>(ga_search(cost, lo, hi, point_of(hand), opt, "elevsim IM-SMC parameters"),
                                  [&](const std::vector<double>& x) { return options_from(x, hand); });
}

nlohmann::json smc_parameters_json(const ImSmcOptions& o) {
  nlohmann::json p, units;
  for (const auto& t : smc_tuned_parameters()) {
    const ImSmcParameter& q = im_smc_parameter(t.key);
    if (q.whole)
      p[t.key] = static_cast<long>(q.get(o));
    else
      p[t.key] = q.get(o);
    units[t.key] = q.unit.empty() ? "1" : q.unit;
  }
  return {{"format", "elevsim-smc-parameters-1"}, {"parameters", p}, {"units", units}};
}

ImSmcOptions load_smc_parameters(const std::string& file, ImSmcOptions hand) {
  const nlohmann::json j = read_json_file(file);
  const std::string what = ": not an IM-SMC parameters file (\"format\": \"elevsim-smc-parameters-1\", \"parameters\")";
  if (!j.is_object() || !j.contains("format") || !j["format"].is_string() ||
      j["format"].get<std::string>() != "elevsim-smc-parameters-1" || !j.contains("parameters") ||
      !j["parameters"].is_object())
    throw InputError(file + what);
  for (const auto& t : smc_tuned_parameters()) {
    const ImSmcParameter& q = im_smc_parameter(t.key);
    if (!j["parameters"].contains(t.key) || !j["parameters"][t.key].is_number())
      throw InputError(file + ": parameters." + t.key + " must be a number");
    const double v = j["parameters"][t.key].get<double>();
    const std::string bad = q.check(v);
    if (!bad.empty()) throw InputError(file + ": parameters." + t.key + " " + bad);
    q.set(hand, v);
  }
  return hand;
}

const TunedPart& ga_smc_parameters_part() {
  static const TunedPart part = [] {
    TunedPart t;
    t.key = "smc_parameters";
    t.label = "GA-SMC";
    t.flag = "--smc-parameters";
    t.file_name = "ga_smc_parameters.json";
    t.file_help = "ga-smc: IM-SMC parameters file (ga_smc_parameters.json, in the units of --smc)";
    t.file_noun = "parameters";
    t.training_key = "smc_training";
    t.hand_cost_key = "hand_parameters_cost_m_s2";
    t.tune = [](const TuningInputs& in, ControllerSetup& s) {
      const SmcFactory make = [&](const ImSmcOptions& o) {
        ControllerSetup trial = s;
        ImSmcOptions& law = trial.hand.at<ImSmcOptions>();
        law = o;
        law.adapt = false;  // the law tuned for the car it is identified on; --adapt moves it later
        return make_controller("im-smc", in.car, trial);
      };
      const SmcTuningResult g =
          tune_smc_parameters(make, s.hand.get<ImSmcOptions>(), in.model, in.car.u_max, s.noise, in.rail, in.ga);
      s.tuned.set(g.tuned);
      return TuningOutcome{g.evaluations, g.cost, g.initial_cost};
    };
    t.json = [](const ControllerSetup& s) { return smc_parameters_json(s.tuned.get<ImSmcOptions>()); };
    t.load = [](const std::string& file, ControllerSetup& s) {
      s.tuned.set(load_smc_parameters(file, s.hand.get<ImSmcOptions>()));
    };
    return t;
  }();
  return part;
}

}  // namespace elevsim
