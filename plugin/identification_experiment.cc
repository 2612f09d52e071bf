#include "plugin/identification_experiment.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include "common/input_error.h"
#include "controllers/excitation_controller.h"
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

  // noise on the 1 kHz record, then block means over dt
  std::mt19937_64 rng(opt.seed * 104729 + 17);
  std::normal_distribution<double> normal(0.0, 1.0);
  const long N = static_cast<long>(ts.rows()) / r;
  d.F.resize(N, in.size());
  d.Y.resize(N, out.size());
  d.Y_clean.resize(N, out.size());
  auto mean = [&](const std::vector<double>& c, long k) {
    double s = 0;
    for (long q = 0; q < r; ++q) s += c[k * r + q];
    return s / r;
  };
  if (!ex.rail_measured) {
    d.rail_unmeasured.resize(N, 4);
    d.x_c_unmeasured.resize(N);
    const std::vector<double>* xr[4] = {&ts.column("xr1"), &ts.column("xr2"), &ts.column("xr3"), &ts.column("xr4")};
    const std::vector<double>& xc = ts.column("x_c");
    for (long k = 0; k < N; ++k) {
      for (int i = 0; i < 4; ++i) d.rail_unmeasured(k, i) = mean(*xr[i], k);
      d.x_c_unmeasured(k) = mean(xc, k);
    }
  }
  for (long k = 0; k < N; ++k) {
    for (size_t j = 0; j < in.size(); ++j) {
      double s = 0;
      for (long q = 0; q < r; ++q) s += (*in[j])[k * r + q];
      d.F(k, j) = s / r;
    }
    for (size_t j = 0; j < out.size(); ++j) {
      double s = 0, c = 0;
      for (long q = 0; q < r; ++q) {
        const double v = (*out[j])[k * r + q];
        c += v;
        s += v + opt.noise_scale * noise_rms[j] * normal(rng);
      }
      d.Y(k, j) = s / r;
      d.Y_clean(k, j) = c / r;
    }
  }
  return d;
}

}  // namespace elevsim
