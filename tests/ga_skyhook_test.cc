// ga-skyhook: skyhook's gains tuned by the GA with GA-LQR's budget on the
// shared training loop. The GA's claim, that the tuned gains cost less than
// the hand gains, checked by evaluating both again outside the GA.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "controllers/laws/passive_controller.h"
#include "controllers/laws/skyhook_controller.h"
#include "controllers/laws/skyhook_gains.h"
#include "controllers/tuning/ga_skyhook_tuning.h"
#include "controllers/tuning/training_loop.h"
#include "tests/test_parameters.h"

namespace elevsim {
namespace {

// a random rail with the default rail's RMS at each roller (1.9e-4 m), its rate
// from the differences (m, m/s)
Eigen::MatrixXd random_rail(long samples, double dt, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0, 1);
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(samples, 8);
  // white noise low-passed at 5 Hz: the car's body modes are driven
  const double a = std::exp(-2 * 3.14159265358979 * 5 * dt);
  Eigen::Vector4d x = Eigen::Vector4d::Zero();
  for (long k = 0; k < samples; ++k) {
    const Eigen::Vector4d prev = x;
    for (int i = 0; i < 4; ++i) x(i) = a * x(i) + std::sqrt(1 - a * a) * 1.9e-4 * n(rng);
    R.block<1, 4>(k, 0) = x.transpose();
    R.block<1, 4>(k, 4) = ((x - prev) / dt).transpose();
  }
  return R;
}

TEST(GaSkyhook, TunedGainsBeatTheHandGainsOnTheTrainingCostEvaluatedAgain) {
  const CarParameters p = test::table2();
  const double dt = 1e-3;
  const DesignModel dm = analytic_design_model(p, dt, 0.005);
  const Eigen::MatrixXd R = random_rail(8000, dt, 5);
  const NoiseModel noise;
  GaOptions o;  // the budget GA-LQR and GA-SMC get: 24 x 20
  o.warmup_s = 2;
  const SkyhookOptions hand;
  const SkyhookTuningResult a = tune_skyhook_gains(hand, p, dm, noise, R, o);
  // evaluated again, outside the GA, with the GA's noise seed
  const double tuned = skyhook_training_cost(a.tuned, p, dm, noise, R, o.seed + 101, o.warmup_s);
  const double by_hand = skyhook_training_cost(hand, p, dm, noise, R, o.seed + 101, o.warmup_s);
  EXPECT_DOUBLE_EQ(tuned, a.cost);
  EXPECT_NEAR(by_hand, a.initial_cost, 1e-9 * by_hand);  // the hand point, through log10 and back
  EXPECT_LT(tuned, 0.95 * by_hand) << "tuned " << tuned << ", hand " << by_hand;
  // and both below the passive car's cost on the same record
  PassiveController passive;
  const double none = controller_training_cost(dm, p.u_max, passive, noise, R, o.seed + 101, o.warmup_s);
  EXPECT_LT(by_hand, none);
  EXPECT_GE(a.evaluations, o.population * (o.generations + 1) / 2);
  // the tuned gains within their search ranges; the untuned ones are the hand ones
  for (const SkyhookGain& k : skyhook_gains()) {
    const double v = a.tuned.*k.member;
    if (k.tuned) {
      EXPECT_GE(std::log10(v), k.log10_lo - 1e-12) << k.key;
      EXPECT_LE(std::log10(v), k.log10_hi + 1e-12) << k.key;
    } else {
      EXPECT_EQ(v, hand.*k.member) << k.key;
    }
  }
  EXPECT_EQ(a.tuned.g, hand.g);
  // the same seed, the same gains
  GaOptions small = o;
  small.population = 6;
  small.generations = 2;
  const SkyhookTuningResult b = tune_skyhook_gains(hand, p, dm, noise, R, small);
  const SkyhookTuningResult c = tune_skyhook_gains(hand, p, dm, noise, R, small);
  for (const SkyhookGain& k : skyhook_gains()) EXPECT_EQ(b.tuned.*k.member, c.tuned.*k.member) << k.key;
}

TEST(GaSkyhook, GainsItCannotBuildCostInfinity) {
  const CarParameters p = test::table2();
  const DesignModel dm = analytic_design_model(p, 1e-3, 0.005);
  SkyhookOptions bad;
  bad.tau_s = -1;
  EXPECT_TRUE(std::isinf(skyhook_training_cost(bad, p, dm, NoiseModel{}, Eigen::MatrixXd::Zero(100, 8), 1, 0)));
}

}  // namespace
}  // namespace elevsim
