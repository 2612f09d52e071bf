#include "controllers/tuning/ga_lqr_tuning.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "common/input_error.h"
#include "controllers/controller_registry.h"
#include "controllers/json_file.h"
#include "controllers/tuning/training_loop.h"

namespace elevsim {

namespace {

// GA-LQR's LQG as the training loop runs it: the Kalman filter updates with the
// limited command, and the command is returned unlimited so that the loop's
// penalty sees how far beyond the limit the weights ask for
class TrainingLqg final : public Controller {
 public:
  TrainingLqg(const DesignModel& dm, const Eigen::MatrixXd& K, const SensorObserver& observer,
              const std::array<double, kShoes>& u_max)
      : nz_(dm.states()), K_(K), observer_(observer), u_max_(u_max) {
    y_.resize(kSensors);
    reset();
  }
  std::string name() const override { return "lqg (training)"; }
  std::string sensors_used() const override { return "accelerometers, tilt, rate gyro, gaps"; }
  void reset() override {
    observer_.reset();
    u_ = Eigen::VectorXd::Zero(kShoes);
  }
  void compute(const Measurement& m, Forces& f) override {
    y_ << m.a_com, m.a_floor, m.theta, m.theta_dot, m.gap[0], m.gap[1], m.gap[2], m.gap[3];
    u_ = -K_ * observer_.correct(y_).head(nz_);
    for (int i = 0; i < kShoes; ++i) f[i] = u_(i);
    limit_forces(u_, u_max_);
    observer_.predict(u_);
  }

 private:
  int nz_;
  Eigen::MatrixXd K_;
  SensorObserver observer_;
  std::array<double, kShoes> u_max_;
  Eigen::VectorXd y_, u_;
};

// the cost of LQR weights with a Kalman filter designed once (it does not depend on them)
double lqg_training_cost_with(const DesignModel& dm, const std::array<double, kShoes>& u_max, const LqrWeights& w,
                              const SensorObserver& observer, const NoiseModel& noise, const Eigen::MatrixXd& R,
                              uint64_t noise_seed, double warmup_s) {
  Eigen::MatrixXd K;
  try {
    K = design_lqr(dm, w);
  } catch (const std::exception&) {
    return std::numeric_limits<double>::infinity();
  }
  TrainingLqg c(dm, K, observer, u_max);
  return controller_training_cost(dm, u_max, c, noise, R, noise_seed, warmup_s);
}

}  // namespace

double lqg_training_cost(const DesignModel& dm, const std::array<double, kShoes>& u_max, const LqrWeights& w,
                         const NoiseModel& noise, const Eigen::MatrixXd& R, uint64_t noise_seed, double warmup_s) {
  SensorObserver observer;
  try {
    observer = design_kalman(dm, noise);
  } catch (const std::exception&) {
    return std::numeric_limits<double>::infinity();
  }
  return lqg_training_cost_with(dm, u_max, w, observer, noise, R, noise_seed, warmup_s);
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
  std::optional<SensorObserver> observer;
  try {
    observer = design_kalman(dm, noise);
  } catch (const std::exception&) {  // every candidate's cost is then infinite
  }
  const auto cost = [&](const std::vector<double>& x) {
    if (!observer) return std::numeric_limits<double>::infinity();
    return lqg_training_cost_with(dm, u_max, weights_from(x), *observer, noise, R, opt.seed + 101, opt.warmup_s);
  };
  return tuned_from<LqrWeights>(ga_search(cost, lo, hi, x0, opt, "elevsim LQR weights"), weights_from);
}

namespace {

const char* const kPerfKeys[kPerformance] = {"acceleration",         "velocity",         "displacement",
                                             "angular_acceleration", "angular_velocity", "angle"};

}  // namespace

nlohmann::json lqr_weights_json(const LqrWeights& w) {
  nlohmann::json q;
  for (int i = 0; i < kPerformance; ++i) q[kPerfKeys[i]] = w.q[i];
  return {{"format", "elevsim-lqr-weights-1"},
          {"q", q},
          {"r", w.r},
          {"units", "q: per (0.03 m/s^2, 1e-3 m/s, 1e-4 m, 0.01 rad/s^2, 1e-4 rad/s, 1e-5 rad)^2; r: per (100 N)^2"}};
}

LqrWeights load_lqr_weights(const std::string& file) {
  const nlohmann::json j = read_json_file(file);
  if (!j.is_object() || !j.contains("format") || !j["format"].is_string())
    throw InputError(file + ": not an LQR weights file (\"format\": \"elevsim-lqr-weights-1\", \"q\", \"r\")");
  if (j.value("format", "") != "elevsim-lqr-weights-1" || !j.contains("q") || !j.contains("r") || !j["r"].is_number())
    throw InputError(file + ": not an LQR weights file (\"format\": \"elevsim-lqr-weights-1\", \"q\", \"r\")");
  LqrWeights w;
  for (int i = 0; i < kPerformance; ++i) {
    if (!j["q"].contains(kPerfKeys[i]) || !j["q"][kPerfKeys[i]].is_number() || j["q"][kPerfKeys[i]].get<double>() < 0)
      throw InputError(file + ": q." + kPerfKeys[i] + " must be a non-negative number");
    w.q[i] = j["q"][kPerfKeys[i]].get<double>();
  }
  w.r = j["r"].get<double>();
  if (!(w.r > 0)) throw InputError(file + ": r must be positive");
  return w;
}

const TunedPart& ga_lqr_weights_part() {
  static const TunedPart part = [] {
    TunedPart t;
    t.key = "weights";
    t.label = "GA-LQR";
    t.flag = "--weights";
    t.file_name = "ga_lqr_weights.json";
    t.file_help = "ga-lqr: LQR weights file (ga_lqr_weights.json)";
    t.file_noun = "weights";
    t.training_key = "training";
    t.hand_cost_key = "hand_weights_cost_m_s2";
    t.tune = [](const TuningInputs& in, ControllerSetup& s) {
      const GaResult g = tune_lqr_weights(in.model, in.car.u_max, s.noise, in.rail, in.ga);
      s.tuned.set(g.tuned);
      return TuningOutcome{g.evaluations, g.cost, g.initial_cost};
    };
    t.json = [](const ControllerSetup& s) { return lqr_weights_json(s.tuned.get<LqrWeights>()); };
    t.load = [](const std::string& file, ControllerSetup& s) { s.tuned.set(load_lqr_weights(file)); };
    return t;
  }();
  return part;
}

}  // namespace elevsim
