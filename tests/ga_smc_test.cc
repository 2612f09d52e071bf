// The GA every tuned controller gets, the closed loop it tunes on, and GA-SMC
// (IM-SMC's parameters tuned with GA-LQR's budget). Checked against a second
// implementation (GA-LQR's own loop), against the discrete frequency response,
// and against the penalty's closed form.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <complex>
#include <limits>
#include <mutex>
#include <random>
#include <set>
#include <stdexcept>

#include "common/input_error.h"
#include "controllers/laws/im_smc_controller.h"
#include "controllers/laws/im_smc_parameters.h"
#include "controllers/laws/passive_controller.h"
#include "controllers/tuning/ga_lqr_tuning.h"
#include "controllers/tuning/ga_search.h"
#include "controllers/tuning/ga_smc_tuning.h"
#include "controllers/tuning/training_loop.h"
#include "tests/analytic_identified.h"
#include "tests/test_parameters.h"

namespace elevsim {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::MatrixXd white_rail(long samples, double rms_m, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0, 1);
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(samples, 8);
  for (long k = 0; k < samples; ++k)
    for (int i = 0; i < 4; ++i) R(k, i) = rms_m * n(rng);
  return R;
}

// the same closed loop as GA-LQR's own (lqg_training_cost), for the LQG
// controller: one cost, two implementations (no command reaches the limit here,
// where the two would differ: LQG limits its commands before the penalty sees them)
TEST(TrainingLoop, LqgControllerCostsWhatGaLqrsOwnLoopComputes) {
  const CarParameters p = test::table2();
  const DesignModel dm = analytic_design_model(p, 1e-3, 0.005);
  const Eigen::MatrixXd R = white_rail(4000, 2e-5, 3);
  const NoiseModel noise;
  LqgController c(dm, p, LqrWeights{}, noise, false, "lqg");
  const double a = controller_training_cost(dm, p.u_max, c, noise, R, 17, 1.0);
  const double b = lqg_training_cost(dm, p.u_max, LqrWeights{}, noise, R, 17, 1.0);
  ASSERT_TRUE(std::isfinite(a));
  EXPECT_NEAR(a, b, 1e-9 * b);
  // a second run repeats the first (the controller is reset)
  EXPECT_DOUBLE_EQ(controller_training_cost(dm, p.u_max, c, noise, R, 17, 1.0), a);
}

// the passive car under a sinusoidal rail, after the transient: the RMS of
// x_c'' is |H(e^{j w T})| |r| / sqrt(2), H = Cp_0 (zI - A)^-1 Br
TEST(TrainingLoop, PassiveCarCostIsTheDiscreteFrequencyResponse) {
  const CarParameters p = test::table2();
  const double dt = 1e-3, f_hz = 1.5, a_m = 1e-4, w = 2 * kPi * f_hz;
  const DesignModel dm = analytic_design_model(p, dt, 0.005);
  const long samples = 120000, warmup = 90000;  // 45 whole periods after 90 s
  Eigen::MatrixXd R(samples, 8);
  for (long k = 0; k < samples; ++k)
    for (int i = 0; i < 4; ++i) R(k, i) = a_m * std::sin(w * k * dt), R(k, 4 + i) = a_m * w * std::cos(w * k * dt);
  NoiseModel none;
  none.accel = none.tilt = none.rate = none.gap = 0;
  PassiveController passive;
  const double cost = controller_training_cost(dm, p.u_max, passive, none, R, 1, warmup * dt);
  using C = std::complex<double>;
  const int nz = dm.states();
  Eigen::VectorXcd r(8);
  for (int i = 0; i < 4; ++i) r(i) = C(0, -a_m), r(4 + i) = C(a_m * w, 0);  // x = Re(-j a e^{jwt}), v = Re(a w e^{jwt})
  const Eigen::MatrixXcd zI_A = std::exp(C(0, w * dt)) * Eigen::MatrixXcd::Identity(nz, nz) - dm.A.cast<C>();
  const C y = (dm.Cp.row(0).cast<C>() * zI_A.partialPivLu().solve(dm.Br.cast<C>() * r))(0);
  const double expected = std::abs(y) / std::sqrt(2.0);
  EXPECT_GT(expected, 1e-4);  // the car moves
  EXPECT_NEAR(cost, expected, 1e-4 * expected);
}

// a command beyond the limit costs rms * (1 + 10 * sum ((|u| - u_max) / u_max)^2 / N):
// every shoe at twice its limit on every tick gives 1 + 10 * 4 = 41 times the cost
// of the same (limited) forces commanded within the limit
TEST(TrainingLoop, CommandsBeyondTheLimitArePenalisedByTheClosedForm) {
  struct Constant final : Controller {
    std::array<double, kShoes> f;
    explicit Constant(const std::array<double, kShoes>& v) : f(v) {}
    std::string name() const override { return "constant"; }
    std::string sensors_used() const override { return "none"; }
    void reset() override {}
    void compute(const Measurement&, Forces& u) override { u = f; }
  };
  const CarParameters p = test::table2();
  const DesignModel dm = analytic_design_model(p, 1e-3, 0.005);
  const Eigen::MatrixXd R = Eigen::MatrixXd::Zero(3000, 8);
  std::array<double, kShoes> at{}, twice{};
  for (int i = 0; i < kShoes; ++i) at[i] = p.u_max[i] * (i % 2 ? 1 : -1), twice[i] = 2 * at[i];
  Constant within(at), beyond(twice);
  const double c_in = controller_training_cost(dm, p.u_max, within, NoiseModel{}, R, 1, 0);
  const double c_out = controller_training_cost(dm, p.u_max, beyond, NoiseModel{}, R, 1, 0);
  ASSERT_GT(c_in, 0);
  EXPECT_NEAR(c_out / c_in, 41.0, 1e-9);
}

TEST(GaSearch, FindsTheMinimumOfAShiftedBowlAndKeepsTheStartWhenItIsBest) {
  const std::vector<double> centre = {0.3, -1.2, 2.0};
  const auto bowl = [&](const std::vector<double>& x) {
    double s = 0;
    for (size_t i = 0; i < x.size(); ++i) s += (x[i] - centre[i]) * (x[i] - centre[i]);
    return s;
  };
  GaOptions o;
  const std::vector<double> lo(3, -4), hi(3, 4);
  const GaSearchResult far = ga_search(bowl, lo, hi, {-3.5, 3.5, -3.5}, o, "bowl");
  EXPECT_NEAR(far.initial_cost, bowl({-3.5, 3.5, -3.5}), 1e-12);
  EXPECT_LT(far.cost, 0.01 * far.initial_cost);
  EXPECT_DOUBLE_EQ(far.cost, bowl(far.x));
  EXPECT_GE(far.evaluations, o.population * (o.generations + 1) / 2);
  const GaSearchResult start = ga_search(bowl, lo, hi, centre, o, "bowl");
  EXPECT_EQ(start.x, centre);  // nothing beats the optimum: the start is kept
  EXPECT_EQ(start.cost, 0.0);
}

TEST(GaSearch, ThreadsGiveTheResultOfOneThreadAndEvaluateEachPointOnce) {
  // a bumpy cost with a non-finite region, so that the search moves every
  // generation and the 1e6 substitute is exercised
  const auto bumpy = [](const std::vector<double>& x) {
    if (x[0] > 3.5) return std::numeric_limits<double>::quiet_NaN();
    double s = 0;
    for (size_t i = 0; i < x.size(); ++i) s += x[i] * x[i] - 2 * std::cos(3 * x[i] + static_cast<double>(i));
    return s;
  };
  GaOptions o;
  o.seed = 7;
  const std::vector<double> lo(4, -4), hi(4, 4), x0 = {3.0, -3.0, 2.0, -1.0};
  const GaSearchResult one = ga_search(bumpy, lo, hi, x0, o, "bumpy");
  std::atomic<int> calls{0};
  std::mutex m;
  std::set<std::vector<double>> seen;
  bool repeated = false;
  const auto counted = [&](const std::vector<double>& x) {
    ++calls;
    std::lock_guard lock(m);
    repeated = repeated || !seen.insert(x).second;
    return bumpy(x);
  };
  for (int threads : {2, 3}) {
    GaOptions t = o;
    t.threads = threads;
    calls = 0;
    seen.clear();
    const GaSearchResult many = ga_search(counted, lo, hi, x0, t, "bumpy");
    EXPECT_EQ(many.x, one.x) << threads << " threads";  // exactly: the same points and costs
    EXPECT_EQ(many.cost, one.cost);
    EXPECT_EQ(many.initial_cost, one.initial_cost);
    EXPECT_EQ(many.evaluations, one.evaluations);
    EXPECT_FALSE(repeated);  // evaluated once each, ahead of the generation that asks for it
    EXPECT_LE(calls.load(), one.evaluations);
    EXPECT_GT(calls.load(), o.population * o.generations / 2);
  }
  GaOptions bad = o;
  bad.threads = 0;
  EXPECT_THROW(ga_search(bumpy, lo, hi, x0, bad, "bumpy"), InputError);
}

TEST(GaSearch, AnErrorInTheCostReachesTheCallerOnEveryThreadCount) {
  const auto failing = [](const std::vector<double>& x) {
    if (x[0] < -1) throw std::runtime_error("cost failed");
    return x[0] * x[0];
  };
  for (int threads : {1, 2}) {
    GaOptions o;
    o.threads = threads;
    EXPECT_THROW(ga_search(failing, {-4.0}, {4.0}, {0.5}, o, "failing"), std::runtime_error) << threads;
  }
}

ImSmcOptions point_sampled() {  // the analytic model's outputs are point samples
  ImSmcOptions o;
  o.block_mean_outputs = false;
  return o;
}

TEST(GaSmc, SameSeedSameParametersNoWorseThanTheHandOnesAndWithinTheirRanges) {
  const CarParameters p = test::table2();
  const DesignModel dm = analytic_design_model(p, 1e-3, 0.005);
  const DiscreteStateSpace identified = test::analytic_as_identified(p, 0.005);
  const NoiseModel noise;
  const SmcFactory make = [&](const ImSmcOptions& o) {
    return std::make_unique<ImSmcController>(identified, test::kOutputs, p, 1e-3, 0.005, noise, o);
  };
  const Eigen::MatrixXd R = white_rail(3000, 1e-4, 9);
  GaOptions o;
  o.population = 6;
  o.generations = 2;
  o.warmup_s = 1;
  const ImSmcOptions hand = point_sampled();
  const SmcTuningResult a = tune_smc_parameters(make, hand, dm, p.u_max, noise, R, o);
  const SmcTuningResult b = tune_smc_parameters(make, hand, dm, p.u_max, noise, R, o);
  for (const auto& t : smc_tuned_parameters())
    EXPECT_EQ(im_smc_parameter(t.key).get(a.tuned), im_smc_parameter(t.key).get(b.tuned)) << t.key;
  EXPECT_TRUE(std::isfinite(a.initial_cost));
  EXPECT_LE(a.cost, a.initial_cost);
  EXPECT_NO_THROW(validate_im_smc_options(a.tuned));
  EXPECT_EQ(a.tuned.block_mean_outputs, false);  // untuned options are the hand ones
  // the reported cost is the tuned law's own
  EXPECT_DOUBLE_EQ(a.cost, smc_training_cost(make, a.tuned, dm, p.u_max, noise, R, o.seed + 101, o.warmup_s));
  EXPECT_DOUBLE_EQ(a.initial_cost, smc_training_cost(make, hand, dm, p.u_max, noise, R, o.seed + 101, o.warmup_s));
}

}  // namespace
}  // namespace elevsim
