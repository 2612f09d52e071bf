#include "controllers/ga_lqr_tuning.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "controllers/training_loop.h"

namespace elevsim {

namespace {

// GA-LQR's LQG as the training loop runs it: the Kalman filter updates with the
// limited command, and the command is returned unlimited so that the loop's
// penalty sees how far beyond the limit the weights ask for
class TrainingLqg final : public Controller {
 public:
  TrainingLqg(const DesignModel& dm, const Eigen::MatrixXd& K, const Eigen::MatrixXd& L,
              const std::array<double, kShoes>& u_max)
      : dm_(dm), K_(K), L_(L), u_max_(u_max) {
    reset();
  }
  std::string name() const override { return "lqg (training)"; }
  std::string sensors_used() const override { return "accelerometers, tilt, rate gyro, gaps"; }
  void reset() override {
    zh_ = Eigen::VectorXd::Zero(dm_.states());
    zp_.resize(dm_.states());
    y_.resize(kSensors);
    u_ = Eigen::VectorXd::Zero(kShoes);
  }
  void compute(const Measurement& m, Forces& f) override {
    y_ << m.a_com, m.a_floor, m.theta, m.theta_dot, m.gap[0], m.gap[1], m.gap[2], m.gap[3];
    zp_ = zh_ + L_ * (y_ - dm_.C * zh_ - dm_.Du * u_);
    u_ = -K_ * zp_;
    for (int i = 0; i < kShoes; ++i) f[i] = u_(i);
    limit_forces(u_, u_max_);
    zh_ = dm_.A * zp_ + dm_.Bu * u_;
  }

 private:
  const DesignModel& dm_;
  Eigen::MatrixXd K_, L_;
  std::array<double, kShoes> u_max_;
  Eigen::VectorXd zh_, zp_, y_, u_;
};

}  // namespace

double lqg_training_cost(const DesignModel& dm, const std::array<double, kShoes>& u_max, const LqrWeights& w,
                         const NoiseModel& noise, const Eigen::MatrixXd& R, uint64_t noise_seed, double warmup_s) {
  Eigen::MatrixXd K, L;
  try {
    K = design_lqr(dm, w);
    L = design_kalman(dm, noise);
  } catch (const std::exception&) {
    return std::numeric_limits<double>::infinity();
  }
  TrainingLqg c(dm, K, L, u_max);
  return controller_training_cost(dm, u_max, c, noise, R, noise_seed, warmup_s);
}

namespace {

LqrWeights weights_from(const std::vector<double>& x) {
  LqrWeights w;
  for (int i = 0; i < kPerformance; ++i) w.q[i] = std::pow(10.0, x[i]);
  w.r = std::pow(10.0, x[kPerformance]);
  return w;
}

}  // namespace

GaResult tune_lqr_weights(const DesignModel& dm, const std::array<double, kShoes>& u_max, const NoiseModel& noise,
                          const Eigen::MatrixXd& R, const GaOptions& opt) {
  std::vector<double> lo(kPerformance + 1, opt.log10_q_min), hi(kPerformance + 1, opt.log10_q_max);
  lo[kPerformance] = opt.log10_r_min;
  hi[kPerformance] = opt.log10_r_max;
  // the hand weights join the first generation
  const LqrWeights hand;
  std::vector<double> x0(kPerformance + 1);
  for (int i = 0; i < kPerformance; ++i) x0[i] = std::log10(std::max(hand.q[i], std::pow(10.0, opt.log10_q_min)));
  x0[kPerformance] = std::log10(hand.r);
  const auto cost = [&](const std::vector<double>& x) {
    return lqg_training_cost(dm, u_max, weights_from(x), noise, R, opt.seed + 101, opt.warmup_s);
  };
  const GaSearchResult g = ga_search(cost, lo, hi, x0, opt, "elevsim LQR weights");
  GaResult res;
  res.weights = weights_from(g.x);
  res.cost = g.cost;
  res.initial_cost = g.initial_cost;
  res.evaluations = g.evaluations;
  return res;
}

}  // namespace elevsim
