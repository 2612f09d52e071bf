// The experiments a real car allows (elevsim identify --experiment parked|moving):
// the car parked at a landing or travelling, the actuators exciting it, the
// outputs only what a car measures. The parked experiment's actuator path is
// checked against the analytic model of the engine's own car.
#include "plugin/identification_experiment.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <unsupported/Eigen/MatrixFunctions>

#include "cases/controller_preparation.h"
#include "common/input_error.h"
#include "controllers/identification/actuator_model_completion.h"
#include "controllers/identification/lifted_identification.h"
#include "controllers/identification/model_resampling.h"
#include "controllers/identification/realisation_coordinates.h"
#include "controllers/identification/sensor_outputs.h"
#include "controllers/laws/im_smc_controller.h"
#include "controllers/model/car_state_space.h"
#include "controllers/model/control_design_model.h"
#include "controllers/model/modal_analysis.h"
#include "controllers/model/transmission_zeros.h"
#include "tests/analytic_identified.h"
#include "tests/cli_process.h"
#include "tests/mujoco_fixture.h"
#include "tests/scratch.h"

namespace elevsim {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kMeasured = {"theta", "a_com", "theta_ddot"};

// |G(j 2 pi f)| of the sum of the four forces (N) to a_com (m/s^2): analytic, continuous
double analytic_gain(const StateSpace& ss, double f) {
  const std::complex<double> s(0, 2 * M_PI * f);
  const Eigen::MatrixXcd G =
      ss.C * (s * Eigen::MatrixXcd::Identity(kStates, kStates) - ss.A).inverse() * ss.B_u + ss.D_u;
  return std::abs(G.row(0).sum());
}

// the same of an identified discrete model (output row `o`), at z = exp(j 2 pi f dt)
double identified_gain(const DiscreteStateSpace& m, int o, double f) {
  const std::complex<double> z = std::exp(std::complex<double>(0, 2 * M_PI * f * m.dt));
  const long n = m.A.rows();
  const Eigen::MatrixXcd G = m.C * (z * Eigen::MatrixXcd::Identity(n, n) - m.A).inverse() * m.B + m.D;
  return std::abs(G.row(o).sum());
}

ENGINE_TEST(IdentificationExperiment, ParkedActuatorPathHasTheHeavyCarsAnalyticModesAndGain) {
  const EngineModel heavy = EngineModel::load("", {"heavy"});
  ExperimentOptions e;
  e.experiment = Experiment::Parked;
  e.rail = false;
  e.duration_s = 60;
  e.seed = 3;
  RailContext rc;
  rc.duration_s = 61;
  const auto rail = make_rail("white", rc);  // handed over, and not played: the car is parked
  const ExperimentData d = run_identification_experiment(heavy, *rail, e);
  ASSERT_EQ(d.input_names, (std::vector<std::string>{"u1", "u2", "u3", "u4"}));
  ASSERT_EQ(d.output_names, kMeasured);                     // no x_c
  EXPECT_EQ(d.rail_unmeasured.cwiseAbs().maxCoeff(), 0.0);  // the rail stood still
  EXPECT_GT(d.x_c_unmeasured.cwiseAbs().maxCoeff(), 1e-6);  // the car moved

  const Realisation r = identify_realisation(d.F, d.Y, d.dt, d.input_names, {});
  EXPECT_EQ(r.model.A.rows(), 8);
  // the car body's lateral and rocking modes (analytic heavy car: 1.318 and 1.703 Hz) within 1%
  const StateSpace an = make_state_space(heavy.parameters(), {Output::CarAcceleration});
  const std::vector<Mode> am = continuous_modes(an.A), im = discrete_modes(r.model.A, d.dt);
  ASSERT_GE(im.size(), 2u);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(im[i].frequency_hz / am[i].frequency_hz, 1.0, 0.01) << "mode " << i;
  // the gain from the summed force to a_com between the body modes and the roller modes,
  // within 5% away from the anti-resonance near 11.5 Hz (measured: 0.994 at 2.5 Hz, 0.997
  // at 5, 0.999 at 20), and that anti-resonance (the gain's minimum over 5..20 Hz) at the
  // analytic car's frequency within 5%: next to a zero the ratio of gains says little (0.93
  // at 10 Hz, 0.65 at 11.5), where it is. Below the first mode the acceleration's gain
  // falls as f^2 towards a double zero that the output-error fit does not pin down; at the
  // modes the gain is the damping's, checked above by the modes
  for (double f : {2.5, 3.0, 5.0, 20.0}) {
    const double ga = analytic_gain(an, f), gi = identified_gain(r.model, 1, f);
    EXPECT_NEAR(gi / ga, 1.0, 0.05) << f << " Hz: analytic " << ga << ", identified " << gi;
  }
  auto minimum_hz = [](const std::function<double(double)>& gain) {
    double best = 5.0;
    for (double f = 5.0; f <= 20.0; f += 0.01)
      if (gain(f) < gain(best)) best = f;
    return best;
  };
  const double fa = minimum_hz([&](double f) { return analytic_gain(an, f); });
  const double fi = minimum_hz([&](double f) { return identified_gain(r.model, 1, f); });
  EXPECT_GT(fa, 6.0);
  EXPECT_LT(fa, 19.0);  // a minimum inside the band, not at its ends
  EXPECT_NEAR(fi / fa, 1.0, 0.05) << "anti-resonance: analytic " << fa << " Hz, identified " << fi << " Hz";
  // completed for im-smc with the engine car's own analytic structure: T maps it closely
  const CompletedModel c = complete_for_im_smc(r.model, d.output_names, heavy.parameters());
  EXPECT_LT(c.rail_map_residual, 0.05);
}

// the installation experiment through a sensor set, 20 s
ExperimentData installation(const EngineModel& car, const SensorSet& set, bool noise, bool offsets,
                            double amplitude_n = kInstallationAmplitude_n, double duration_s = 20) {
  ExperimentOptions e;
  e.experiment = Experiment::Installation;
  e.rail = false;
  e.gap_outputs = true;
  e.dt = 0.002;
  e.duration_s = duration_s;
  e.amplitude_n = amplitude_n;
  e.seed = 5;
  e.sensors.set = set.name;
  static_cast<SensorDensities&>(e.sensors.noise) = set.density;
  e.sensors.noise.on = noise;
  e.sensors.noise.bias = offsets ? set.bias : SensorBias{};
  e.sensors.response = set.response;
  RailContext rc;
  rc.duration_s = duration_s + 5;
  const auto rail = make_rail("white", rc);  // not played: the car is parked
  return run_identification_experiment(car, *rail, e);
}

const std::vector<std::string> kThroughSensors = {"a_com_sensor", "theta_ddot", "theta_dot", "gap1",
                                                  "gap2",         "gap3",       "gap4"};

ENGINE_TEST(IdentificationExperiment,
            InstallationRecordsTheSensorsAsDeliveredWithTheirOffsetsZeroedAndLowPassesUndone) {
  const EngineModel light = EngineModel::load("", {"light"});
  // typical sensors without noise: their low-passes, coupling and offsets, and
  // nothing else, stand between the car and the record
  const ExperimentData d = installation(light, sensor_set("typical"), false, true);
  ASSERT_EQ(d.input_names, (std::vector<std::string>{"u1", "u2", "u3", "u4"}));
  ASSERT_EQ(d.output_names, kThroughSensors);  // no x_c, no theta, no x_c''
  ASSERT_EQ(d.Y.rows(), 10000);
  // the record is the engine's own signals through the one prefilter, the
  // same on both sides: each sensor's own low-pass undone and its offset
  // zeroed at rest. An offset left in (1 mg, 1e-3 rad, 5e-5 rad/s) or a
  // low-pass not undone (300 Hz on the accelerometers, 1 kHz on the force
  // sensors) would be orders of magnitude above this
  for (Eigen::Index j = 0; j < d.Y.cols(); ++j) {
    const double rms = std::sqrt(d.Y_clean.col(j).squaredNorm() / d.Y.rows());
    EXPECT_GT(rms, 0) << d.output_names[j];
    EXPECT_LT((d.Y.col(j) - d.Y_clean.col(j)).cwiseAbs().maxCoeff(), 1e-6 * rms) << d.output_names[j];
  }
  // the inputs are the force sensors, which read the force acting (|u| up to the amplitude)
  EXPECT_GT(d.F.cwiseAbs().maxCoeff(), 0.9 * kInstallationAmplitude_n);
  EXPECT_LT(d.F.cwiseAbs().maxCoeff(), 1.01 * kInstallationAmplitude_n);
}

ENGINE_TEST(IdentificationExperiment, InstallationNeverReadsTheInclinometerOrWhatNoSensorSees) {
  const EngineModel light = EngineModel::load("", {"light"});
  const SensorSet& typical = sensor_set("typical");
  const ExperimentData d = installation(light, typical, true, true);
  // the tilt sensor's coupling, noise and offset changed: not one bit of the record moves
  SensorSet other = typical;
  other.response.tilt_reads_lateral_acceleration = false;
  other.response.tilt_hz = 1;
  other.density.tilt = 100 * typical.density.tilt;
  other.bias.tilt_rad = 0.1;
  const ExperimentData e = installation(light, other, true, true);
  EXPECT_EQ((d.Y - e.Y).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((d.F - e.F).cwiseAbs().maxCoeff(), 0.0);
  // the noise is the set's: the gyro's (its density at 1 kHz, added after its
  // 100 Hz low-pass) through the record's chain, that low-pass undone, the
  // prefilter and the 2 ms means, worked out here on white noise of its own
  const double per_sample = typical.density.rate * std::sqrt(500.0);
  std::mt19937_64 rng(1);
  std::normal_distribution<double> white(0.0, per_sample);
  FirstOrderLowPassInverse undo(FirstOrderLowPass(typical.response.rate_hz, 1e-3));
  FirstOrderLowPass prefilter(kInstallationPrefilter_hz, 1e-3);
  double sum2 = 0;
  const int blocks = 200000;
  for (int k = 0; k < blocks; ++k) {
    const double a = prefilter.step(undo.step(white(rng))), b = prefilter.step(undo.step(white(rng)));
    sum2 += 0.25 * (a + b) * (a + b);
  }
  const double expected = std::sqrt(sum2 / blocks);
  const Eigen::VectorXd n = d.Y.col(2) - d.Y_clean.col(2);
  const double sd = std::sqrt(n.squaredNorm() / n.size());
  EXPECT_NEAR(sd / expected, 1.0, 0.05) << "gyro noise " << sd << " rad/s against " << expected;
}

ENGINE_TEST(IdentificationExperiment, InstallationThroughTypicalSensorsGivesTheHeavyCarsModesTiltAndAcceleration) {
  const EngineModel heavy = EngineModel::load("", {"heavy"});
  const ExperimentData d = installation(heavy, sensor_set("typical"), true, true, kInstallationAmplitude_n, 60);
  RealisationOptions ro;
  ro.order = 12;
  const Realisation r = identify_realisation(d.F, d.Y, d.dt, d.input_names, ro);
  const CarOutputs co = car_outputs_from_sensors(r.model, d.output_names, kGravity);
  ASSERT_EQ(co.outputs, (std::vector<std::string>{"theta", "a_com", "theta_ddot", "gap1", "gap2", "gap3", "gap4"}));
  // the body modes (analytic heavy car: 1.318 and 1.703 Hz) within 1 %
  const StateSpace an = make_state_space(heavy.parameters(), {Output::CarAcceleration, Output::Tilt});
  const std::vector<Mode> am = continuous_modes(an.A), im = discrete_modes(co.model.A, d.dt);
  ASSERT_GE(im.size(), 2u);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(im[i].frequency_hz / am[i].frequency_hz, 1.0, 0.01) << "mode " << i;
  // the derived rows against the analytic car's, summed force to output, between
  // the body modes and the rollers' band (measured: x_c'' within 0.8 %, theta
  // within 2.5 %; with the prefilter at the gyro's 100 Hz instead, theta was off
  // by 5 to 11 %, the gyro's noise up to 250 Hz weighing in the fit)
  const auto gain = [&](int row_an, int row_id, double f) {
    const std::complex<double> s(0, 2 * M_PI * f);
    const Eigen::MatrixXcd G =
        an.C.row(row_an) * (s * Eigen::MatrixXcd::Identity(kStates, kStates) - an.A).inverse() * an.B_u +
        an.D_u.row(row_an);
    const std::complex<double> z = std::exp(s * d.dt);
    const long n = co.model.A.rows();
    const Eigen::MatrixXcd H =
        co.model.C.row(row_id) * (z * Eigen::MatrixXcd::Identity(n, n) - co.model.A).inverse() * co.model.B +
        co.model.D.row(row_id);
    return std::abs(H.sum()) / std::abs(G.sum());
  };
  for (double f : {2.5, 3.0, 5.0}) {
    EXPECT_NEAR(gain(0, 1, f), 1.0, 0.02) << "x_c'' at " << f << " Hz";
    EXPECT_NEAR(gain(1, 0, f), 1.0, 0.04) << "theta at " << f << " Hz";
  }
  // completed for im-smc: the analytic structure maps onto it closely
  const CompletedModel c = complete_for_im_smc(co.model, co.outputs, heavy.parameters());
  EXPECT_LT(c.rail_map_residual, 0.02);
}

ENGINE_TEST(IdentificationExperiment, MovingCarKeepsTheRailAsAnUnmeasuredInput) {
  const EngineModel light = EngineModel::load("");
  ExperimentOptions e;
  e.experiment = Experiment::Moving;
  e.rail = false;
  e.duration_s = 20;
  RailContext rc;
  rc.duration_s = 21;
  const auto rail = make_rail("white", rc);
  const ExperimentData d = run_identification_experiment(light, *rail, e);
  EXPECT_EQ(d.input_names.size(), 4u);
  EXPECT_EQ(d.output_names, kMeasured);
  EXPECT_GT(d.rail_unmeasured.cwiseAbs().maxCoeff(), 1e-5);  // the rail ran, unmeasured
  // an exact experiment's inputs cannot be asked of it
  e.rail = true;
  EXPECT_THROW(run_identification_experiment(light, *rail, e), InputError);
}

using cli::Result;
using cli::run;
using cli::scratch;

// IM-SMC's identification (the exact experiment with the gaps at 2 ms, as
// cases/controller_preparation runs it) against the engine's own car, entry by
// entry in the car's coordinates (controllers/identification/realisation_coordinates.h), and
// the zeros of the channel IM-SMC inverts on it (controllers/model/transmission_zeros.h)
struct AgainstTheCar {
  RealisationComparison entries;
  double feedthrough = 0;  // the forces' feedthrough into a_com and theta_ddot: |D_u - D_car| / |D_car|
  std::vector<ContinuousZero> sliding_zeros;  // from v = [F; M] to s, 1-40 Hz
};
// the point-sampled model read with the state at the first sample of each block
// instead of half a record step before it: C_mean M0^-1, M0 = (1/r) sum_{q<r}
// exp(Ac q delta), D as identified (what the product did before)
ContinuousModel read_at_the_first_sample(ContinuousModel cm, double dt, double delta) {
  const int r = static_cast<int>(std::lround(dt / delta));
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(cm.Ac.rows(), cm.Ac.cols());
  for (int q = 0; q < r; ++q) M += (cm.Ac * (q * delta)).exp();
  cm.C = cm.C * (M / r).inverse();
  return cm;
}
AgainstTheCar against_the_car(const ContinuousModel& cm, const std::vector<std::string>& outputs,
                              const CarParameters& p) {
  AgainstTheCar out;
  out.entries = test::compare_with_analytic_car(cm, outputs, p);
  const test::ForceFeedthrough f = test::force_feedthrough(cm, outputs, p);
  out.feedthrough = (f.identified - f.car).norm() / f.car.norm();
  return out;
}
AgainstTheCar im_smc_model_against_the_car(bool at_the_first_sample) {
  const EngineModel light = EngineModel::load("");
  const ExperimentOptions e = im_smc_identification_experiment();
  RailContext rc;
  rc.duration_s = e.duration_s + 1;
  rc.seed = e.seed;
  const auto rail = make_rail("white", rc);
  const ExperimentData d = run_identification_experiment(light, *rail, e);
  const Realisation real = identify_realisation(d.F, d.Y, d.dt, d.input_names, {});
  EXPECT_EQ(real.model.A.rows(), kStates);
  EXPECT_EQ(d.input_names, (std::vector<std::string>{"u1", "u2", "u3", "u4", "xr1", "xr2", "xr3", "xr4"}));
  const ContinuousModel cm = at_the_first_sample ? read_at_the_first_sample(to_continuous(real.model), d.dt, 0.001)
                                                 : with_point_sampled_outputs(to_continuous(real.model), d.dt, 0.001);
  AgainstTheCar out = against_the_car(cm, d.output_names, light.parameters());
  if (!at_the_first_sample) {
    ImSmcOptions smc;  // the law built from the identified model, which it converts itself
    const ImSmcController law(real.model, d.output_names, light.parameters(), 1e-3, kDefaultActuatorLag_s, NoiseModel{},
                              smc);
    for (const ContinuousZero& z : transmission_zeros(law.A(), law.Bu() * law.allocation(), law.sliding(), 1e-3))
      if (z.frequency_hz > 1 && z.frequency_hz < 40) out.sliding_zeros.push_back(z);
  }
  return out;
}

ENGINE_TEST(IdentificationExperiment, BlockMeansReadAtTheirMidpointsGiveTheCarsColumnsFeedthroughAndSlidingZeros) {
  // inputs and outputs are block means of the same record samples: the model's
  // state is half a record step before each block (with_point_sampled_outputs).
  // Read so, every force and rail column is within 1 % of the car's (measured
  // 0.44 and 0.74 %) and the forces' feedthrough within 1 % (0.35 %); read
  // with the state at the block's first sample and the feedthrough as
  // identified, the columns are 4 and 7 % off and the feedthrough 8 %
  // (docs/identification.md, "A model in step with the car")
  const AgainstTheCar mid = im_smc_model_against_the_car(false);
  EXPECT_LT(mid.entries.observability_fit, 2e-3);
  EXPECT_LT(mid.entries.dynamics, 2e-3);
  EXPECT_LT(mid.entries.outputs, 5e-3);
  EXPECT_LT(mid.entries.input_columns.head(4).maxCoeff(), 0.01);  // the forces u1..u4
  EXPECT_LT(mid.entries.input_columns.tail(4).maxCoeff(), 0.01);  // the rail x_r1..x_r4, its rate folded in
  EXPECT_LT(mid.feedthrough, 0.01);
  const AgainstTheCar first = im_smc_model_against_the_car(true);
  EXPECT_LT(first.entries.dynamics, 2e-3);
  EXPECT_GT(first.entries.input_columns.head(4).minCoeff(), 5 * mid.entries.input_columns.head(4).maxCoeff());
  EXPECT_GT(first.entries.input_columns.tail(4).minCoeff(), 5 * mid.entries.input_columns.tail(4).maxCoeff());
  EXPECT_GT(first.feedthrough, 0.05);
  // IM-SMC's sliding channel: the car's zero pair at 11.43 Hz has damping 0.072
  // and the roller modes' pair 0.241 (docs/control.md 5e); read at the first
  // sample the identified pair sat on the unit circle or outside it (-0.048..0.003
  // over eight identifications), read at the midpoints it is inside
  std::vector<double> d11;
  for (const ContinuousZero& z : mid.sliding_zeros)
    if (z.frequency_hz > 10 && z.frequency_hz < 13) d11.push_back(z.damping);
  ASSERT_EQ(d11.size(), 2u);
  for (double d : d11) EXPECT_GT(d, 0.03);
}

ENGINE_TEST(IdentificationExperiment, IdentifyNamesTheExperimentAndWritesAModelImSmcTakes) {
  const fs::path out = scratch("parked");
  const Result r =
      run("identify --experiment parked --duration 30 --validation-duration 20 --warmup 5 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(std::ifstream(out / "identification.json"));
  EXPECT_EQ(j["experiment"]["name"], "parked");
  EXPECT_EQ(j["experiment"]["rail"], "still");
  EXPECT_EQ(j["experiment"]["inputs"], (std::vector<std::string>{"u1", "u2", "u3", "u4"}));
  EXPECT_EQ(j["experiment"]["outputs"], kMeasured);
  EXPECT_EQ(j["outputs"], kMeasured);
  EXPECT_FALSE(j["fit_percent"].contains("x_c"));
  // the actuator path of a parked car fits its validation run closely
  for (const auto& name : kMeasured) EXPECT_GT(j["fit_percent"][name].get<double>(), 90) << name;
  const auto m = nlohmann::json::parse(std::ifstream(out / "identified_model.json"));
  EXPECT_EQ(m["experiment"], "parked");
  EXPECT_EQ(m["inputs"].size(), 8u);  // completed: u1..u4, xr1..xr4
  EXPECT_EQ(m["outputs"][0], "x_c");
  EXPECT_EQ(m["identified_state_space"]["inputs"].size(), 4u);
  // x_c, the double integral of a_com, against the engine's x_c of the validation run
  EXPECT_GT(j["completed_for_im_smc"]["fit_percent_with_true_rail"]["x_c"].get<double>(), 90);

  // the same model drives im-smc (--identified), and the exact experiment stays the default
  const fs::path run_out = scratch("parked_run");
  const Result rr = run("run --controller im-smc --duration 3 --warmup 1 --identified " +
                        (out / "identified_model.json").string() + " --out " + run_out.string());
  EXPECT_EQ(rr.status, 0) << rr.output;
  fs::remove_all(out);
  fs::remove_all(run_out);
}

ENGINE_TEST(IdentificationExperiment, BadExperimentFlagsAreRefused) {
  const fs::path out = scratch("refused");
  auto refused = [&](const std::string& args, const std::string& fragment) {
    cli::expect_usage_error(args + " --out " + out.string(), fragment, out);
  };
  refused("identify --experiment standing",
          "--experiment: 'standing' is not an experiment (exact, parked, moving or installation)");
  refused("identify --experiment moving --inputs u,xr", "the moving experiment's inputs are the forces u alone");
  // the lists are the registry's (every law that needs the car identified): their first and the paper's own
  for (const std::string flag : {"--experiment", "--smc-model"}) {
    const std::string run = "run --controller passive " + flag + (flag == "--experiment" ? " parked" : " eq15");
    refused(run + " --duration 3 --warmup 1", flag + " is for lqg, ");
    refused(run + " --duration 3 --warmup 1", ", im-smc, ");
  }
  refused("run --controller im-smc --smc-model lqr --duration 3 --warmup 1", "--smc-model");
  refused("identify --input-means block", "--input-means");
}

ENGINE_TEST(IdentificationExperiment, CommissioningInstallationIsRecordedAndReadsOnlyTheSensors) {
  const fs::path out = scratch("installation_run");
  const Result r =
      run("run --controller im-smc --commissioning installation --duration 3 --warmup 1 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(std::ifstream(out / "metrics.json"));
  EXPECT_EQ(j["control"]["commissioning"], "installation");
  EXPECT_EQ(j["control"]["identification_experiment"], "installation");
  const auto& id = j["controller_preparation"]["identified"];
  EXPECT_EQ(id["commissioning"], "installation");
  EXPECT_EQ(id["amplitude_n"].get<double>(), kInstallationAmplitude_n);
  EXPECT_EQ(id["through_sensors"]["sensors"], "typical");  // the run's set, the default
  EXPECT_EQ(id["through_sensors"]["recorded_inputs"], (std::vector<std::string>{"u1", "u2", "u3", "u4"}));
  EXPECT_EQ(id["through_sensors"]["recorded_outputs"], kThroughSensors);
  // the model the law takes has theta and x_c'' as derived rows, x_c from the completion
  EXPECT_EQ(id["outputs"][0], "theta");
  EXPECT_EQ(id["outputs"][1], "a_com");
  EXPECT_LT(id["completed_for_im_smc"]["rail_map_residual"].get<double>(), 0.02);
  // accepted: its acceleration fits a second run of its own closely, and the run has no note
  EXPECT_TRUE(id["acceptance"]["passed"].get<bool>());
  EXPECT_EQ(id["acceptance"]["output"], "a_com_sensor");
  EXPECT_GT(id["acceptance"]["fit_percent"]["a_com_sensor"].get<double>(), 90);
  EXPECT_FALSE(j.contains("notes"));
  EXPECT_EQ(r.output.find("note:"), std::string::npos) << r.output;
  fs::remove_all(out);

  // the heavy car through low-cost sensors: its model fails the acceptance
  // check (measured: 59.6 % on the identify command's validation run, 60 s),
  // also from the longest record; the run says so on the terminal and in
  // metrics.json, and still runs
  const Result low =
      run("run --controller im-smc --load heavy --commissioning installation --sensors low-cost "
          "--duration 3 --warmup 1 --out " +
          out.string());
  ASSERT_EQ(low.status, 0) << low.output;
  EXPECT_NE(low.output.find("elevsim: note: the heavy car's identified model (installation experiment) fits its "
                            "a_com_sensor at"),
            std::string::npos)
      << low.output;
  const auto lj = nlohmann::json::parse(std::ifstream(out / "metrics.json"));
  EXPECT_FALSE(lj["controller_preparation"]["identified"]["acceptance"]["passed"].get<bool>());
  EXPECT_LT(lj["controller_preparation"]["identified"]["acceptance"]["fit_percent"]["a_com_sensor"].get<double>(),
            kAcceptanceFit_percent);
  ASSERT_EQ(lj["notes"].size(), 1u);
  // commissioned again from longer records (60, 240, 960 s), each one's fit
  // recorded, the best-fitting one kept (measured 64.6, 77.5, 72.5 %: the
  // 240 s one)
  const auto& acceptance = lj["controller_preparation"]["identified"]["acceptance"];
  const auto& records = acceptance["records"];
  ASSERT_EQ(records.size(), static_cast<size_t>(kCommissioningAttempts));
  double best = -1, best_duration = 0;
  for (int i = 0; i < kCommissioningAttempts; ++i) {
    EXPECT_DOUBLE_EQ(records[i]["duration_s"].get<double>(), 60 * std::pow(kCommissioningRecordGrowth, i));
    EXPECT_FALSE(records[i]["passed"].get<bool>());
    if (records[i]["fit_percent"].get<double>() > best)
      best = records[i]["fit_percent"].get<double>(), best_duration = records[i]["duration_s"].get<double>();
  }
  EXPECT_GT(best, records[0]["fit_percent"].get<double>() + 5);
  EXPECT_DOUBLE_EQ(acceptance["fit_percent"]["a_com_sensor"].get<double>(), best);
  EXPECT_DOUBLE_EQ(lj["controller_preparation"]["identified"]["duration_s"].get<double>(), best_duration);
  EXPECT_NE(low.output.find("the best of 3 records (60, 240 and 960 s)"), std::string::npos) << low.output;
  fs::remove_all(out);
  // compare keeps the note too, once for the controllers that share the model
  const Result cmp =
      run("compare --load heavy --controllers passive,lqg,im-smc --commissioning installation "
          "--sensors low-cost --duration 3 --warmup 1 --out " +
          out.string());
  ASSERT_EQ(cmp.status, 0) << cmp.output;
  const auto cj = nlohmann::json::parse(std::ifstream(out / "comparison.json"));
  ASSERT_EQ(cj["notes"].size(), 1u);
  EXPECT_EQ(cj["notes"][0], lj["notes"][0]);
  fs::remove_all(out);

  // identify through the low-cost set: named, and its derived rows against the car's own
  const fs::path idout = scratch("installation_identify");
  const Result ri =
      run("identify --load light --experiment installation --sensors low-cost --gap-outputs --order 12 "
          "--amplitude 250 --dt 0.002 --duration 40 --validation-duration 20 --warmup 5 --out " +
          idout.string());
  ASSERT_EQ(ri.status, 0) << ri.output;
  const auto ij = nlohmann::json::parse(std::ifstream(idout / "identification.json"));
  EXPECT_EQ(ij["experiment"]["name"], "installation");
  EXPECT_EQ(ij["experiment"]["sensors"], "low-cost");
  EXPECT_EQ(ij["outputs"], kThroughSensors);
  // against the car's own theta and x_c'' of the validation run (measured: 85 % and 81 % on
  // the low-cost set, 97 % and 99 % on the typical set, the same run)
  EXPECT_GT(ij["completed_for_im_smc"]["fit_percent_with_true_rail"]["theta"].get<double>(), 80);
  EXPECT_GT(ij["completed_for_im_smc"]["fit_percent_with_true_rail"]["a_com"].get<double>(), 75);
  const auto m = nlohmann::json::parse(std::ifstream(idout / "identified_model.json"));
  EXPECT_EQ(m["sensors"], "low-cost");
  fs::remove_all(idout);
}

// smaller actuators: the installation's excitation takes the same share of
// their limit (it refused 250 N on 150 N actuators before)
ENGINE_TEST(IdentificationExperiment, TheInstallationExcitesSmallerActuatorsWithinTheirLimit) {
  EXPECT_DOUBLE_EQ(installation_amplitude_n(300), kInstallationAmplitude_n);
  EXPECT_DOUBLE_EQ(installation_amplitude_n(150), 125);
  EXPECT_DOUBLE_EQ(installation_amplitude_n(1000), kInstallationAmplitude_n);
  const fs::path out = scratch("installation_150");
  const Result r = run("run --controller lqg --force-limit 150 --duration 3 --warmup 1 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(std::ifstream(out / "metrics.json"));
  EXPECT_DOUBLE_EQ(j["controller_preparation"]["identified"]["amplitude_n"].get<double>(), 125);
  fs::remove_all(out);
}

ENGINE_TEST(IdentificationExperiment, CommissioningFlagsThatDisagreeAreRefused) {
  const fs::path out = scratch("commissioning_refused");
  auto refused = [&](const std::string& args, const std::string& fragment) {
    cli::expect_usage_error(args + " --out " + out.string(), fragment, out);
  };
  // the list is the registry's (every law with a model to commission): its first and the paper's own
  refused("run --controller passive --commissioning paper --duration 3 --warmup 1", "--commissioning is for lqg, ");
  refused("run --controller passive --commissioning paper --duration 3 --warmup 1", ", im-smc, ");
  // the installation is the default: a paper experiment names the paper's commissioning
  refused("run --controller im-smc --experiment parked --duration 3 --warmup 1",
          "--experiment parked is one of the paper's settings: name --commissioning paper with it");
  refused("run --controller im-smc --commissioning installation --experiment parked --duration 3 --warmup 1",
          "--experiment parked is one of the paper's settings");
  refused("run --controller im-smc --commissioning paper --experiment installation --duration 3 --warmup 1",
          "--experiment installation is --commissioning installation");
  refused("run --controller im-smc --commissioning factory --duration 3 --warmup 1", "--commissioning");
  refused("identify --sensors low-cost", "--sensors and --sensor-bias are for --experiment installation");
}

ENGINE_TEST(IdentificationExperiment, SweepFilesSweepTheExperimentForImSmcAlone) {
  const fs::path spec = scratch("experiment.toml"), out = scratch("sweep_experiment");
  std::ofstream(spec) << "[sweep]\nduration_s = 12\n[grid]\ncontroller = [\"passive\", \"im-smc\"]\n"
                         "experiment = [\"exact\", \"parked\", \"installation\"]\n";
  const Result r = run("sweep " + spec.string() + " --dry-run --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("4 cases"), std::string::npos) << r.output;  // passive: the installation only
  EXPECT_NE(r.output.find(" im-smc 0 0.005 on 1 12 off parked"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" im-smc 0 0.005 on 1 12 off installation"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(" passive 0 0.005 on 1 12 off parked"), std::string::npos) << r.output;
  // the installation runs as the commissioning it is (its own flag on the other commands)
  const fs::path ran = scratch("sweep_installation");
  std::ofstream(spec) << "[sweep]\nduration_s = 4\nwarmup_s = 1\n[grid]\ncontroller = [\"im-smc\"]\n"
                         "experiment = [\"installation\"]\n";
  const Result ri = run("sweep " + spec.string() + " --jobs 1 --out " + ran.string());
  ASSERT_EQ(ri.status, 0) << ri.output;
  std::ifstream csv(ran / "results.csv");
  const std::string table((std::istreambuf_iterator<char>(csv)), std::istreambuf_iterator<char>());
  EXPECT_NE(table.find("installation"), std::string::npos) << table;
  fs::remove_all(ran);
  std::ofstream(spec) << "[grid]\nexperiment = [\"standing\"]\n";
  const Result bad = run("sweep " + spec.string() + " --dry-run --out " + out.string());
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("grid.experiment: 'standing' is not exact, parked, moving or installation"),
            std::string::npos)
      << bad.output;
  fs::remove(spec);
}

}  // namespace
}  // namespace elevsim
