#include "plugin/identification_experiment.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "common/comma_list.h"
#include "common/input_error.h"
#include "controllers/identification/excitation_controller.h"
#include "controllers/sensor_chain.h"
#include "plugin/engine_simulation.h"

namespace elevsim {

const std::vector<ExperimentEntry>& experiment_entries() {
  static const std::vector<ExperimentEntry> list = {
      {Experiment::Exact, "exact",
       "inputs u1..u4 and the exact rail at every roller xr1..xr4, outputs x_c, theta, a_com, theta_ddot", true, true},
      {Experiment::Parked, "parked",
       "the car at a landing, the rail still: inputs u1..u4, outputs theta, a_com, theta_ddot (what a car measures)",
       false, false},
      {Experiment::Moving, "moving",
       "the car travelling, the rail an unmeasured input: inputs u1..u4, outputs theta, a_com, theta_ddot", true,
       false},
      {Experiment::Installation, "installation",
       "the parked experiment through the run's sensor set, the sensors zeroed at rest first: inputs the force "
       "sensors u1..u4, outputs the accelerometers (a_com_sensor, theta_ddot from the pair), the rate gyro theta_dot",
       false, false, true}};
  return list;
}

const ExperimentEntry& experiment_entry(Experiment e) {
  for (const auto& x : experiment_entries())
    if (x.experiment == e) return x;
  throw std::logic_error("unknown experiment");
}

std::string experiment_names() {
  std::vector<std::string> names;
  for (const ExperimentEntry& x : experiment_entries()) names.emplace_back(x.name);
  return one_of(names);
}

Experiment parse_experiment(const std::string& name, const std::string& field) {
  for (const auto& x : experiment_entries())
    if (name == x.name) return x.experiment;
  throw InputError::about_fields(field + ": '" + InputError::literal(name) + "' is not an experiment (" +
                                 experiment_names() + ")");
}

namespace {
class StillRail final : public RailExcitation {
 public:
  void at(double, RailSample& out) const override { out = RailSample{}; }
  std::string describe() const override { return "still (the car parked at a landing)"; }
};

// the installation's channels, as the host delivers them to a controller
enum Channel { kAccelCom, kAccelFloor, kRate, kGap1, kForce1 = kGap1 + kShoes, kChannels = kForce1 + kShoes };

// Records each tick's Measurement (only what the sensor set gives) and holds
// the actuators still for `rest_s`, then plays the excitation on its own clock.
class InstallationRecorder final : public Controller {
 public:
  InstallationRecorder(Controller& excitation, double rest_s, long ticks)
      : excitation_(excitation), rest_s_(rest_s), ticks_(ticks) {
    rows_.reserve(static_cast<size_t>(ticks_ * kChannels));
  }
  std::string name() const override { return "installation-recorder"; }
  std::string sensors_used() const override { return "accelerometers, rate gyro, gaps, force sensors"; }
  void reset() override {
    excitation_.reset();
    rows_.clear();
  }
  void compute(const Measurement& y, Forces& u) override {
    if (static_cast<long>(rows_.size()) < ticks_ * kChannels) {
      rows_.push_back(y.a_com);
      rows_.push_back(y.a_floor);
      rows_.push_back(y.theta_dot);
      for (int i = 0; i < kShoes; ++i) rows_.push_back(y.gap[i]);
      for (int i = 0; i < kShoes; ++i) rows_.push_back(y.force[i]);
    }
    if (y.t < rest_s_ - 1e-9) {
      u.fill(0.0);
      return;
    }
    Measurement e = y;
    e.t -= rest_s_;
    excitation_.compute(e, u);
  }
  // ticks x kChannels
  Eigen::MatrixXd record() const {
    const long n = static_cast<long>(rows_.size()) / kChannels;
    Eigen::MatrixXd M(n, kChannels);
    for (long k = 0; k < n; ++k)
      for (int j = 0; j < kChannels; ++j) M(k, j) = rows_[static_cast<size_t>(k * kChannels + j)];
    return M;
  }

 private:
  Controller& excitation_;
  double rest_s_;
  long ticks_;
  std::vector<double> rows_;
};

// the first N blocks of r rows from row `from`, their means summed in sample
// order (analysis/decimation's block_means sums in Eigen's order, which differs
// in the last bits for r >= 3: this keeps every block-mean identification as it was)
Eigen::MatrixXd block_means_from(const Eigen::MatrixXd& M, long from, long r, long N) {
  Eigen::MatrixXd B(N, M.cols());
  for (long k = 0; k < N; ++k)
    for (Eigen::Index j = 0; j < M.cols(); ++j) {
      double sum = 0;
      for (long q = 0; q < r; ++q) sum += M(from + k * r + q, j);
      B(k, j) = sum / r;
    }
  return B;
}

// the record's columns brought to one response: each channel's own datasheet
// low-pass undone and one prefilter applied, from the first tick on (the host's
// filters start there too). The same filter on the inputs and the outputs leaves
// the car's map between them as it is; as the prefilter of a prediction-error
// fit it weighs the fit towards the band below its corner and keeps the noise
// above it out. Returns the prefilter's corner: kInstallationPrefilter_hz, or
// the slowest sensor's corner if lower.
double prefilter_record(Eigen::MatrixXd& M, const SensorResponse& f, double period) {
  const auto corner_of = [&](int j) {
    return j <= kAccelFloor ? f.accel_hz : j == kRate ? f.rate_hz : j < kForce1 ? f.gap_hz : f.force_hz;
  };
  double common_hz = kInstallationPrefilter_hz;
  for (int j = 0; j < kChannels; ++j)
    if (corner_of(j) > 0) common_hz = std::min(common_hz, corner_of(j));
  for (int j = 0; j < kChannels; ++j) {
    if (corner_of(j) == common_hz) continue;
    FirstOrderLowPassInverse own(FirstOrderLowPass(corner_of(j), period));
    FirstOrderLowPass common(common_hz, period);
    for (long k = 0; k < M.rows(); ++k) M(k, j) = common.step(own.step(M(k, j)));
  }
  return common_hz;
}

// the engine's own columns, noise-free, through the same prefilter (rows x names)
Eigen::MatrixXd prefiltered_columns(const Table& ts, const std::vector<std::string>& names, double common_hz,
                                    double period) {
  Eigen::MatrixXd T(static_cast<Eigen::Index>(ts.rows()), static_cast<Eigen::Index>(names.size()));
  for (size_t j = 0; j < names.size(); ++j) {
    const std::vector<double>& c = ts.column(names[j]);
    FirstOrderLowPass common(common_hz, period);
    for (size_t k = 0; k < ts.rows(); ++k)
      T(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)) = common.step(c[k]);
  }
  return T;
}

// installation: the parked car read through the sensor set (the header's comment)
ExperimentData run_installation(const EngineModel& engine, ExcitationController& excite, const ExperimentOptions& opt,
                                long r) {
  const double period = 1e-3;  // the host's tick and the record's row: 1 kHz
  const long rest = std::lround(kZeroing_s / period);
  const long ticks = rest + std::lround(opt.duration_s / period);
  InstallationRecorder rec(excite, kZeroing_s, ticks);
  SimulationOptions so;
  so.duration_s = kZeroing_s + opt.duration_s;
  so.sample_rate_hz = 1000;
  so.host.control_rate_hz = 1.0 / period;
  so.host.noise = opt.sensors.noise;
  so.host.noise.seed = opt.seed * 7919 + 31;  // the experiment's own noise and offsets
  so.host.sensors = opt.sensors.response;
  const StillRail still;
  const Table ts = simulate_engine(engine, &rec, still, so);
  Eigen::MatrixXd M = rec.record();
  if (M.rows() < ticks) throw std::logic_error("the installation record is short");
  const double common_hz = prefilter_record(M, opt.sensors.response, period);
  // zeroed at rest: each sensor's mean over the rest's last kZeroingMean_s
  const long z0 = rest - std::lround(kZeroingMean_s / period);
  const Eigen::RowVectorXd zero = M.middleRows(z0, rest - z0).colwise().mean();
  M.rowwise() -= zero;

  const CarParameters& p = engine.parameters();
  const long N = (ticks - rest) / r;
  // the signals the model is identified between (1 kHz, from the excitation's start)
  const auto signals = [&](const Eigen::MatrixXd& S) {
    Eigen::MatrixXd X(S.rows(), 4 + 3 + (opt.gap_outputs ? kShoes : 0));
    for (int i = 0; i < kShoes; ++i) X.col(i) = S.col(kForce1 + i);
    X.col(4) = S.col(kAccelCom);
    X.col(5) = (S.col(kAccelFloor) - S.col(kAccelCom)) / p.floor_height;
    X.col(6) = S.col(kRate);
    for (int i = 0; i < kShoes && opt.gap_outputs; ++i) X.col(7 + i) = S.col(kGap1 + i);
    return X;
  };
  const Eigen::MatrixXd X = block_means_from(signals(M), rest, r, N);
  // the same signals noise-free and without offsets, from the engine's own
  // columns at the same instants (Y - Y_clean is the sensors' noise alone), in the channels' order
  std::vector<std::string> engine_columns = {"a_com_sensor", "a_floor_sensor", "theta_dot"};
  for (int i = 1; i <= kShoes; ++i) engine_columns.push_back("gap" + std::to_string(i));
  for (int i = 1; i <= kShoes; ++i) engine_columns.push_back("u" + std::to_string(i));
  const Eigen::MatrixXd Xc =
      block_means_from(signals(prefiltered_columns(ts, engine_columns, common_hz, period)), rest, r, N);

  ExperimentData d;
  d.dt = opt.dt;
  d.experiment = opt.experiment;
  for (int i = 1; i <= kShoes; ++i) d.input_names.push_back("u" + std::to_string(i));
  d.output_names = {"a_com_sensor", "theta_ddot", "theta_dot"};
  d.output_units = {"m/s^2", "rad/s^2", "rad/s"};
  for (int i = 1; i <= kShoes && opt.gap_outputs; ++i) {
    d.output_names.push_back("gap" + std::to_string(i));
    d.output_units.push_back("m");
  }
  const Eigen::Index ny = static_cast<Eigen::Index>(d.output_names.size());
  d.F = X.leftCols(kShoes);
  d.Y = X.middleCols(kShoes, ny);
  d.Y_clean = Xc.middleCols(kShoes, ny);
  d.rail_unmeasured = Eigen::MatrixXd::Zero(N, kShoes);
  // what no sensor gives, through the prefilter too: x_c, theta, x_c''
  const Eigen::MatrixXd H =
      block_means_from(prefiltered_columns(ts, {"x_c", "theta", "a_com"}, common_hz, period), rest, r, N);
  d.x_c_unmeasured = H.col(0);
  d.car_unmeasured = H.rightCols(2);
  return d;
}
}  // namespace

ExperimentData run_identification_experiment(const EngineModel& engine, const RailExcitation& rail,
                                             const ExperimentOptions& opt) {
  if (opt.excite != "prbs" && opt.excite != "multisine")
    throw InputError::about_fields("{excite}: use prbs or multisine");
  const double umax = engine.parameters().u_max[0];
  if (!(opt.amplitude_n > 0 && opt.amplitude_n <= umax))
    throw InputError::about_fields("{amplitude_n} must be in (0, " + std::to_string(umax) +
                                   "] N (the actuators' force limit)");
  if (!opt.forces && !opt.rail) throw InputError("--inputs: keep at least one of u, xr");
  const ExperimentEntry& ex = experiment_entry(opt.experiment);
  if (!ex.rail_measured && (opt.rail || !opt.forces))
    throw InputError(std::string("--inputs: the ") + ex.name + " experiment's inputs are the forces u alone");
  const long r = std::lround(opt.dt * 1000.0);
  if (r < 1 || std::abs(r * 1e-3 - opt.dt) > 1e-12)
    throw InputError::about_fields("{dt} must be a multiple of 0.001 s");

  ExcitationController excite(
      opt.excite == "prbs" ? ExcitationController::Kind::Prbs : ExcitationController::Kind::Multisine, opt.amplitude_n,
      opt.seed, std::max(0.02, opt.dt));
  if (ex.through_sensors) return run_installation(engine, excite, opt, r);
  SimulationOptions so;
  so.duration_s = opt.duration_s;
  so.sample_rate_hz = 1000;
  const StillRail still;
  const Table ts = simulate_engine(engine, &excite, ex.rail_moves ? rail : still, so);

  ExperimentData d;
  d.dt = opt.dt;
  d.experiment = opt.experiment;
  std::vector<const std::vector<double>*> in;
  for (int i = 1; i <= 4 && opt.forces; ++i) {
    d.input_names.push_back("u" + std::to_string(i));
    in.push_back(&ts.column("u" + std::to_string(i)));
  }
  for (int i = 1; i <= 4 && opt.rail; ++i) {
    d.input_names.push_back("xr" + std::to_string(i));
    in.push_back(&ts.column("xr" + std::to_string(i)));
  }
  d.output_names = {"x_c", "theta", "a_com", "theta_ddot"};
  d.output_units = {"m", "rad", "m/s^2", "rad/s^2"};
  std::vector<double> noise_rms(kSensorNoiseRms, kSensorNoiseRms + 4);
  if (!ex.rail_measured) {  // what a car measures: no x_c
    d.output_names.erase(d.output_names.begin());
    d.output_units.erase(d.output_units.begin());
    noise_rms.erase(noise_rms.begin());
  }
  for (int i = 1; i <= 4 && opt.gap_outputs; ++i) {
    d.output_names.push_back("gap" + std::to_string(i));
    d.output_units.push_back("m");
    noise_rms.push_back(kSensorNoiseRms[4]);
  }
  std::vector<const std::vector<double>*> out;
  for (const auto& n : d.output_names) out.push_back(&ts.column(n));

  // noise on the 1 kHz record, then each sample time's block means of the
  // samples k r .. k r + r - 1, inputs and outputs alike: the midpoint rule of
  // each signal's mean over one interval, half a record step before the block,
  // which is what the model's zero-order hold needs of a force through the
  // actuator lag and a rail that are not held (with_point_sampled_outputs)
  std::mt19937_64 rng(opt.seed * 104729 + 17);
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto record = [&](const std::vector<const std::vector<double>*>& cols) {
    Eigen::MatrixXd M(ts.rows(), cols.size());
    for (size_t j = 0; j < cols.size(); ++j)
      for (size_t k = 0; k < ts.rows(); ++k) M(k, j) = (*cols[j])[k];
    return M;
  };
  const auto block_means_of = [&](const Eigen::MatrixXd& M, long N) { return block_means_from(M, 0, r, N); };
  const long N = static_cast<long>(ts.rows()) / r;
  d.F = block_means_of(record(in), N);
  const Eigen::MatrixXd clean = record(out);
  Eigen::MatrixXd noisy = clean;
  // drawn block by block, output by output, sample by sample
  for (long k = 0; k < N; ++k)
    for (Eigen::Index j = 0; j < noisy.cols(); ++j)
      for (long q = 0; q < r; ++q) noisy(k * r + q, j) += opt.noise_scale * noise_rms[j] * normal(rng);
  d.Y = block_means_of(noisy, N);
  d.Y_clean = block_means_of(clean, N);
  if (!ex.rail_measured) {
    d.rail_unmeasured =
        block_means_of(record({&ts.column("xr1"), &ts.column("xr2"), &ts.column("xr3"), &ts.column("xr4")}), N);
    d.x_c_unmeasured = block_means_of(record({&ts.column("x_c")}), N).col(0);
  }
  return d;
}

}  // namespace elevsim
