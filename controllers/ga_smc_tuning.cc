#include "controllers/ga_smc_tuning.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "controllers/im_smc_parameters.h"
#include "controllers/training_loop.h"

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
  const GaSearchResult g = ga_search(cost, lo, hi, point_of(hand), opt, "elevsim IM-SMC parameters");
  SmcTuningResult res;
  res.options = options_from(g.x, hand);
  res.cost = g.cost;
  res.initial_cost = g.initial_cost;
  res.evaluations = g.evaluations;
  return res;
}

}  // namespace elevsim
