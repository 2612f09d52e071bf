#include "plugin/identification_experiment.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include "analysis/decimation.h"
#include "common/input_error.h"
#include "controllers/identification/excitation_controller.h"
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
       false}};
  return list;
}

const ExperimentEntry& experiment_entry(Experiment e) {
  for (const auto& x : experiment_entries())
    if (x.experiment == e) return x;
  throw std::logic_error("unknown experiment");
}

std::string experiment_names() {
  std::string s;
  const auto& l = experiment_entries();
  for (size_t i = 0; i < l.size(); ++i) s += (i == 0 ? "" : i + 1 == l.size() ? " or " : ", ") + std::string(l[i].name);
  return s;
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
}  // namespace

const char* input_means_name(ExperimentOptions::InputMeans m) {
  return m == ExperimentOptions::InputMeans::Interval ? "interval" : "block";
}

ExperimentOptions::InputMeans parse_input_means(const std::string& name) {
  if (name == "block") return ExperimentOptions::InputMeans::Block;
  if (name == "interval") return ExperimentOptions::InputMeans::Interval;
  throw InputError::about_fields("{input_means}: '" + InputError::literal(name) + "' is not block or interval");
}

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

  // noise on the 1 kHz record, then each sample time's means: the outputs'
  // block means (the samples k r .. k r + r - 1, what a sensor averaging over
  // the sample gives: with_point_sampled_outputs undoes it) and the inputs'
  // block means too, or their interval means over [k dt, (k + 1) dt] (the
  // forces through the actuator lag and the rail are not held between samples)
  std::mt19937_64 rng(opt.seed * 104729 + 17);
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto record = [&](const std::vector<const std::vector<double>*>& cols) {
    Eigen::MatrixXd M(ts.rows(), cols.size());
    for (size_t j = 0; j < cols.size(); ++j)
      for (size_t k = 0; k < ts.rows(); ++k) M(k, j) = (*cols[j])[k];
    return M;
  };
  // the first N blocks' means, summed in sample order (analysis/decimation's
  // block_means sums in Eigen's order, which differs in the last bits for r >= 3:
  // this keeps every block-mean identification as it was)
  const auto block_means_of = [&](const Eigen::MatrixXd& M, long N) {
    Eigen::MatrixXd B(N, M.cols());
    for (long k = 0; k < N; ++k)
      for (Eigen::Index j = 0; j < M.cols(); ++j) {
        double sum = 0;
        for (long q = 0; q < r; ++q) sum += M(k * r + q, j);
        B(k, j) = sum / r;
      }
    return B;
  };
  const bool interval = opt.input_means == ExperimentOptions::InputMeans::Interval;
  const long N = interval ? (static_cast<long>(ts.rows()) - 1) / r : static_cast<long>(ts.rows()) / r;
  const auto input_means = [&](const Eigen::MatrixXd& M) {
    return interval ? Eigen::MatrixXd(interval_means(M, r).topRows(N)) : block_means_of(M, N);
  };
  d.F = input_means(record(in));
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
        input_means(record({&ts.column("xr1"), &ts.column("xr2"), &ts.column("xr3"), &ts.column("xr4")}));
    d.x_c_unmeasured = block_means_of(record({&ts.column("x_c")}), N).col(0);
  }
  return d;
}

}  // namespace elevsim
