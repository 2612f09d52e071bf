// The time base of `elevsim identify --data`: the record's time column is the
// sample time, --dt decimates it by block means, and a --dt that is not a whole
// multiple of it, or shorter, is refused. The record comes from the analytic
// model (first-order-hold simulation), not from the engine.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "analysis/decimation.h"
#include "common/input_error.h"
#include "controllers/model/car_state_space.h"
#include "controllers/model/linear_simulator.h"
#include "controllers/model/modal_analysis.h"
#include "tests/cli_process.h"
#include "tests/scratch.h"
#include "tests/test_parameters.h"

namespace elevsim {
namespace {

namespace fs = std::filesystem;

TEST(Decimation, BlockMeansOfARampAreTheBlockMidpoints) {
  Eigen::MatrixXd X(23, 2);
  for (int k = 0; k < 23; ++k) X.row(k) << k, -2.0 * k;
  const Eigen::MatrixXd Y = block_means(X, 5);
  ASSERT_EQ(Y.rows(), 4);  // the partial last block (rows 20-22) is dropped
  for (int k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(Y(k, 0), 5 * k + 2.0);
    EXPECT_DOUBLE_EQ(Y(k, 1), -2.0 * (5 * k + 2.0));
  }
  EXPECT_EQ(block_means(X, 1), X);
  EXPECT_THROW(block_means(X, 0), std::invalid_argument);
}

TEST(Decimation, BlockMeansRemoveWhatWouldAliasOntoZero) {
  // a sine at the new sample rate (m samples a period) would alias onto 0 Hz:
  // the mean over each block is zero; one at a tenth of it passes at sinc gain
  const int m = 10;
  Eigen::MatrixXd X(100 * m, 2);
  for (int k = 0; k < X.rows(); ++k) X.row(k) << std::sin(2 * M_PI * k / m + 0.3), std::sin(2 * M_PI * k / (10.0 * m));
  const Eigen::MatrixXd Y = block_means(X, m);
  EXPECT_LT(Y.col(0).cwiseAbs().maxCoeff(), 1e-12);
  const double gain = std::sin(M_PI / 10) / (m * std::sin(M_PI / (10.0 * m)));  // |H| at 0.1 / dt
  EXPECT_NEAR(Y.col(1).cwiseAbs().maxCoeff(), gain, 0.02);
}

TEST(Decimation, OnlyWholeMultiplesOfTheSampleTime) {
  EXPECT_EQ(whole_multiple(0.005, 0.0005), 10);
  EXPECT_EQ(whole_multiple(0.002, 0.002), 1);
  EXPECT_EQ(whole_multiple(0.005 * (1 + 5e-4), 0.0005), 10);  // within kWholeMultipleTolerance
  EXPECT_EQ(whole_multiple(0.0007, 0.0005), 0);
  EXPECT_EQ(whole_multiple(0.0002, 0.0005), 0);  // shorter: no upsampling
  EXPECT_EQ(whole_multiple(0.005, 0), 0);
}

void expect_time_error(const std::vector<double>& t, const std::string& fragment) {
  std::vector<int> lines(t.size());
  for (size_t i = 0; i < t.size(); ++i) lines[i] = static_cast<int>(i) + 2;  // a header on line 1
  try {
    record_sample_time(t, lines, "rec.csv", "t");
    ADD_FAILURE() << "accepted: " << fragment;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Decimation, TimeColumnIncreasesStrictlyAndUniformly) {
  std::vector<int> lines = {2, 3, 4, 5, 6};
  EXPECT_DOUBLE_EQ(record_sample_time({0, 0.5e-3, 1e-3, 1.5e-3, 2e-3}, lines, "rec.csv", "t"), 0.5e-3);
  // steps within 0.1% of the first are uniform
  EXPECT_NEAR(record_sample_time({0, 1, 2.0009, 3.0009, 4}, lines, "rec.csv", "t"), 1.0, 1e-12);
  expect_time_error({0, 1, 2, 2, 3}, "rec.csv:5: time column 't' does not increase strictly");
  expect_time_error({0, 1, 2, 1.5, 3}, "rec.csv:5: time column 't' does not increase strictly");
  expect_time_error({0, 1, 2, 3.002, 4}, "rec.csv:5: time column 't' is not uniform");
  expect_time_error({3, 2, 1}, "rec.csv:3: time column 't' does not increase strictly");
  expect_time_error({0}, "fewer than 2 samples");
}

// the heavy car of models/car.xml (3000 kg, 6072 kg m^2), otherwise Table 2
CarParameters heavy_car() {
  CarParameters p = test::table2();
  p.m_c = 3000;
  p.I_c = 6072;
  return p;
}

// 50 s at 2 kHz of the heavy car driven by its four actuators (independent
// PRBS, +-100 N, 20 ms holds), simulated by the analytic model's exact
// first-order hold, with the documented sensor noise added
const fs::path& two_kilohertz_record() {
  static const fs::path file = [] {
    const double ts = 0.0005;
    const long n = 100000;
    const StateSpace ss = make_state_space(heavy_car());
    std::mt19937_64 rng(7);
    std::bernoulli_distribution flip(0.5);
    std::normal_distribution<double> unit(0, 1);
    Eigen::MatrixXd inputs = Eigen::MatrixXd::Zero(n, kRailInputs + kForceInputs);  // rail at rest
    for (int i = 0; i < kForceInputs; ++i)
      for (long k = 0; k < n; k += 40)
        inputs.block(k, kRailInputs + i, std::min(40L, n - k), 1).setConstant(flip(rng) ? 100 : -100);
    const Eigen::MatrixXd y = simulate_foh(ss, inputs, ts);
    const double noise[4] = {1e-6, 1e-6, 3e-3, 3e-3};  // x_c, theta, a_com, theta_ddot
    // one file per process: ctest runs the tests of this file in processes side by side
    const fs::path f = elevsim::test::scratch_root() / ("elevsim_time_base_2khz_" + std::to_string(getpid()) + ".csv");
    std::ofstream out(f);
    out.precision(12);
    out << "t,u1,u2,u3,u4,x_c,theta,a_com,theta_ddot\n";
    for (long k = 0; k < n; ++k) {
      out << k * ts;
      for (int i = 0; i < kForceInputs; ++i) out << ',' << inputs(k, kRailInputs + i);
      for (int o = 0; o < 4; ++o) out << ',' << y(k, o) + noise[o] * unit(rng);
      out << '\n';
    }
    return f;
  }();
  return file;
}

using elevsim::cli::Result;
using elevsim::cli::run;
using elevsim::cli::scratch;

const std::string kColumns = " --inputs u1,u2,u3,u4 --outputs x_c,theta,a_com,theta_ddot";

TEST(IdentifyTimeBase, TwoKilohertzRecordAtFiveMillisecondsGivesTheAnalyticModes) {
  const fs::path out = scratch("modes");
  const Result r = run("identify --data " + two_kilohertz_record().string() + " --time t --dt 0.005" + kColumns +
                       " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("100000 samples at 0.0005 s (time column 't'), block means of 10: 10000 samples at dt "
                          "0.005 s"),
            std::string::npos)
      << r.output;
  const auto j = nlohmann::json::parse(std::ifstream(out / "identification.json"));
  EXPECT_DOUBLE_EQ(j["dt_s"].get<double>(), 0.005);
  EXPECT_EQ(j["samples"], 7000);  // 70% of 10 000
  EXPECT_EQ(j["validation"]["decimation"]["factor"], 10);
  EXPECT_EQ(j["validation"]["decimation"]["method"], "block_mean");
  EXPECT_EQ(j["model_order"], 8);  // the two anti-symmetric roller modes are not seen from the car
  // the car body's two modes (lateral 1.318 Hz, rocking 1.703 Hz) within 1%
  const std::vector<Mode> analytic = continuous_modes(make_state_space(heavy_car()).A);
  EXPECT_NEAR(analytic[0].frequency_hz, 1.318, 5e-4);
  EXPECT_NEAR(analytic[1].frequency_hz, 1.703, 5e-4);
  ASSERT_GE(j["modes"].size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const double f = j["modes"][i]["frequency_hz"];
    EXPECT_NEAR(f / analytic[i].frequency_hz, 1.0, 0.01) << "mode " << i << ": " << f << " Hz";
  }
  const auto model = nlohmann::json::parse(std::ifstream(out / "identified_model.json"));
  EXPECT_EQ(model["output_sampling"], "block_mean");
  EXPECT_DOUBLE_EQ(model["block_mean_subsample_s"].get<double>(), 0.0005);
}

void expect_refused(const std::string& args, const std::string& fragment, const fs::path& out) {
  const Result r = run(args + " --out " + out.string());
  EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(fragment), std::string::npos) << args << "\n" << r.output;
  EXPECT_FALSE(fs::exists(out)) << "partial output for " << args;
}

TEST(IdentifyTimeBase, DtThatIsNotAMultipleOrDoesNotDecimateIsRefused) {
  const fs::path out = scratch("refused");
  const std::string rec = " --data " + two_kilohertz_record().string() + kColumns;
  expect_refused("identify" + rec + " --time t --dt 0.0007",
                 "--dt 0.0007 s is not a whole multiple of the sample time of " + two_kilohertz_record().string() +
                     ", 0.0005 s (time column 't'; nearest: 0.0005 or 0.001 s)",
                 out);
  expect_refused("identify" + rec + " --dt 0.0002",
                 "--dt 0.0002 s is shorter than the sample time of " + two_kilohertz_record().string() +
                     ", 0.0005 s (time column 't'): --dt decimates, it does not set the sample time",
                 out);
  expect_refused("identify" + rec + " --time t --sample-time 0.005",
                 "--sample-time is for a record without a time "
                 "column",
                 out);
}

}  // namespace
}  // namespace elevsim
