#include "controllers/ga_skyhook_tuning.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "controllers/skyhook_gains.h"
#include "controllers/training_loop.h"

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
  const GaSearchResult g = ga_search(cost, lo, hi, point_of(hand), opt, "elevsim skyhook gains");
  SkyhookTuningResult res;
  res.options = options_from(g.x, hand);
  res.cost = g.cost;
  res.initial_cost = g.initial_cost;
  res.evaluations = g.evaluations;
  return res;
}

}  // namespace elevsim
