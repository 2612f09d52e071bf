// The control laws on the analytic model: resampling of identified models,
// IM-SMC's nominal stability, reaching condition and robustness, LQG, GA-LQR.
#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <random>

#include "controllers/estimators/load_correction.h"
#include "controllers/identification/model_resampling.h"
#include "controllers/identification/online_identifier.h"
#include "controllers/laws/im_smc_controller.h"
#include "controllers/laws/lqg_controller.h"
#include "controllers/laws/passive_controller.h"
#include "controllers/model/car_state_space.h"
#include "controllers/model/control_design_model.h"
#include "controllers/model/discretization.h"
#include "controllers/tuning/ga_lqr_tuning.h"
#include "tests/analytic_identified.h"
#include "tests/linear_closed_loop.h"
#include "tests/test_parameters.h"

extern std::atomic<long> g_allocations;  // tests/rls_test.cc

namespace elevsim {
namespace {

using test::analytic_as_identified;
using test::kOutputs;

ImSmcOptions point_sampled() {  // the analytic model's outputs are point samples, not block means
  ImSmcOptions o;
  o.block_mean_outputs = false;
  return o;
}

TEST(ModelResampling, FiveMillisecondModelAtOneMillisecondIsTheExactZoh) {
  const CarParameters p = test::table2();
  const DiscreteStateSpace slow = analytic_as_identified(p, 0.005), fast = analytic_as_identified(p, 0.001);
  const DiscreteStateSpace r = resample(slow, 0.001);
  EXPECT_LT((r.A - fast.A).norm(), 1e-9 * fast.A.norm());
  EXPECT_LT((r.B - fast.B).norm(), 1e-7 * fast.B.norm());
  DiscreteStateSpace neg = slow;
  neg.A(0, 0) = -0.5;
  neg.A.row(0).tail(kStates - 1).setZero();
  neg.A.col(0).tail(kStates - 1).setZero();
  EXPECT_THROW(resample(neg, 0.001), std::runtime_error);
}

// the load correction of an identified model, on the analytic model: the light
// car corrected to the load m/m0, I/I0 is the heavy car (same coordinates)
TEST(LoadCorrection, TheLightCarCorrectedIsTheHeavyCar) {
  const CarParameters light = test::table2();
  CarParameters heavy = light;
  heavy.m_c = 3000;
  heavy.I_c = 6072;
  const ContinuousModel l = to_continuous(analytic_as_identified(light, 0.002));
  const ContinuousModel h = to_continuous(analytic_as_identified(heavy, 0.002));
  const ContinuousModel c = correct_for_load(l, kOutputs, light.h, {heavy.m_c / light.m_c, heavy.I_c / light.I_c});
  EXPECT_LT((c.Ac - h.Ac).norm(), 1e-6 * h.Ac.norm());
  EXPECT_LT((c.Bc - h.Bc).norm(), 1e-6 * h.Bc.norm());
  EXPECT_LT((c.C - h.C).norm(), 1e-6 * h.C.norm());
  EXPECT_LT((c.D - h.D).norm(), 1e-5 * h.D.norm());  // through the matrix logarithm's rounding
  // and it changed something: the two cars differ
  EXPECT_GT((l.Ac - h.Ac).norm(), 1e-3 * h.Ac.norm());
  // a model without the position outputs has no physical coordinates
  std::vector<std::string> no_gaps = kOutputs;
  no_gaps[4] = "other";
  EXPECT_THROW(correct_for_load(l, no_gaps, light.h, {2, 2}), std::invalid_argument);
}

// the closed loop of a controller's law z -> u on its own design model
Eigen::MatrixXd closed_loop(const ImSmcController& k) {
  const int nz = static_cast<int>(k.A().rows());
  Eigen::MatrixXd Kc(4, nz);
  for (int j = 0; j < nz; ++j) {  // linear part: the switching term is odd and bounded by eta
    Eigen::VectorXd e = Eigen::VectorXd::Zero(nz);
    e(j) = 1.0;
    Kc.col(j) = k.law(e * 1e3);  // |s| >> delta: the switching term is ~ eta s/|s|, negligible at this scale
    Kc.col(j) /= 1e3;
  }
  return k.A() + k.Bu() * Kc;
}

TEST(ImSmc, NominalClosedLoopIsStableAndReachesTheBoundaryLayer) {
  const CarParameters p = test::table2();
  const ImSmcController k(analytic_as_identified(p, 0.005), kOutputs, p, 1e-3, 0.005, NoiseModel{}, point_sampled());
  const Eigen::MatrixXd Acl = closed_loop(k);
  const double radius = Acl.eigenvalues().cwiseAbs().maxCoeff();
  EXPECT_LT(radius, 1.0);
  // reaching (docs/control.md): the envelope of V = |s|^2 falls from block to block of
  // 100 ms (the law does not predict the lag and the rollers ring, so V is
  // not monotonic step by step) while outside the boundary layer, and s ends in it
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0, 1);
  const int nz = static_cast<int>(k.A().rows());
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd z(nz);
    for (int i = 0; i < nz; ++i) z(i) = 1e-2 * n(rng);  // |s| ~ 100 delta
    z.tail(4).setZero();
    double previous = INFINITY;
    int outside = 0;
    for (int block = 0; block < 30; ++block) {
      double vmax = 0;
      for (int s = 0; s < 100; ++s) {
        vmax = std::max(vmax, (k.sliding() * z).squaredNorm());
        z = k.A() * z + k.Bu() * k.law(z);
      }
      if (std::sqrt(vmax) > 10 * k.options().delta) {
        ++outside;
        EXPECT_LT(vmax, previous) << "trial " << trial << " block " << block;
      }
      previous = vmax;
    }
    EXPECT_GT(outside, 0);  // the condition was exercised
    EXPECT_LT((k.sliding() * z).norm(), 10 * k.options().delta);
  }
}

// a controller on a plant whose parameters differ from the design, fed by the
// plant's sensors; returns the RMS of x_c'' over the last 5 s of 10 s of rail
double closed_loop_rms(Controller& c, const CarParameters& plant, double lag_s, uint64_t seed) {
  return test::linear_closed_loop(c, analytic_design_model(plant, 1e-3, lag_s), seed, 10000).rms;
}

using Zero = test::ZeroController;

TEST(ImSmc, StaysStableWithThirtyPercentErrorInMassAndContactStiffness) {
  const CarParameters design = test::table2();
  for (double dm : {0.7, 1.0, 1.3})
    for (double dk : {0.7, 1.0, 1.3}) {
      CarParameters plant = design;
      plant.m_c *= dm;
      plant.I_c *= dm;
      for (double& k : plant.k2) k *= dk;
      ImSmcController c(analytic_as_identified(design, 0.005), kOutputs, design, 1e-3, 0.005, NoiseModel{},
                        point_sampled());
      Zero passive;
      const double rms = closed_loop_rms(c, plant, 0.005, 11), rms0 = closed_loop_rms(passive, plant, 0.005, 11);
      EXPECT_TRUE(std::isfinite(rms)) << "mass x" << dm << ", k2 x" << dk;
      EXPECT_LT(rms, 0.5 * rms0) << "mass x" << dm << ", k2 x" << dk;  // still controls, not just bounded
    }
}

TEST(ControlStep, ImSmcAndLqgAllocateNothing) {
  const CarParameters p = test::table2();
  ImSmcController smc(analytic_as_identified(p, 0.005), kOutputs, p, 1e-3, 0.005, NoiseModel{}, point_sampled());
  LqgController lqg(analytic_design_model(p, 1e-3, 0.005), p, LqrWeights{}, NoiseModel{}, false, "lqg");
  Measurement y;
  y.a_com = 0.01, y.theta = 1e-6, y.gap[0] = 1e-5;
  Forces u{};
  smc.compute(y, u);
  lqg.compute(y, u);
  const long before = g_allocations.load();
  for (int k = 0; k < 100; ++k) {
    smc.compute(y, u);
    lqg.compute(y, u);
  }
  EXPECT_EQ(g_allocations.load(), before);
  // im-smc-map: the mapped rail into the observer and the equivalent control
  ImSmcOptions mo = point_sampled();
  mo.rail_map = true;
  ImSmcController mapped(analytic_as_identified(p, 0.005), kOutputs, p, 1e-3, 0.005, NoiseModel{}, mo);
  y.rail_map[0] = 1e-4, y.rail_map[2] = -1e-4;
  mapped.compute(y, u);
  const long before_map = g_allocations.load();
  for (int k = 0; k < 100; ++k) mapped.compute(y, u);
  EXPECT_EQ(g_allocations.load(), before_map);
  // the online identification of the lifted model, watching a passive car
  OnlineIdentifier watcher(std::make_unique<PassiveController>(), 1e-3, p.floor_height);
  for (int k = 0; k < 50; ++k) watcher.compute(y, u);  // past the first full window
  const long before_watch = g_allocations.load();
  for (int k = 0; k < 500; ++k) {
    y.a_com = 0.01 * std::sin(0.05 * k), y.force[2] = 10 * std::cos(0.02 * k), y.rail_map[1] = 1e-4 * std::sin(0.1 * k);
    watcher.compute(y, u);
  }
  EXPECT_EQ(g_allocations.load(), before_watch);
  EXPECT_GT(watcher.updates(), 100);
  // the adaptive law: estimator update every tick, the law re-interpolated every 50
  ImSmcOptions ao = point_sampled();
  ao.adapt = true;
  ao.model_mass_kg = p.m_c;
  ao.model_inertia_kgm2 = p.I_c;
  ao.adapt_warmup_s = 0;
  ImSmcController adaptive(analytic_as_identified(p, 0.005), kOutputs, p, 1e-3, 0.005, NoiseModel{}, ao);
  adaptive.reset();
  adaptive.compute(y, u);
  const long before_adaptive = g_allocations.load();
  for (int k = 0; k < 500; ++k) {
    y.a_com = 0.01 * std::sin(0.05 * k), y.gap[1] = 1e-5 * std::cos(0.03 * k), y.force[0] = 10 * std::sin(0.07 * k);
    adaptive.compute(y, u);
  }
  EXPECT_EQ(g_allocations.load(), before_adaptive);
  EXPECT_NE(adaptive.design_load().mass, 1.0);  // the interpolation did run
  // the counter sees Eigen's allocations (so the checks above can fail)
  const Eigen::MatrixXd M = Eigen::MatrixXd::Random(20, 20);
  const Eigen::VectorXd x = Eigen::VectorXd::Random(20);
  const long mark = g_allocations.load();
  const Eigen::VectorXd Mx = M * x;
  EXPECT_GT(g_allocations.load(), mark);
  EXPECT_NE(Mx(0), 12345.0);
}

TEST(ForceLimit, ScalesAllFourTogetherSoTheForceAndMomentKeepTheirRatio) {
  const std::array<double, kShoes> u_max = {300, 300, 300, 200};
  Eigen::VectorXd u(4);
  u << 600, -150, 300, 0;
  EXPECT_DOUBLE_EQ(limit_forces(u, u_max), 0.5);
  EXPECT_DOUBLE_EQ(u(0), 300);
  EXPECT_DOUBLE_EQ(u(1), -75);
  EXPECT_DOUBLE_EQ(u(2), 150);
  EXPECT_DOUBLE_EQ(u(3), 0);
  u << 0, 0, 0, -400;  // the tightest rating decides
  EXPECT_DOUBLE_EQ(limit_forces(u, u_max), 0.5);
  EXPECT_DOUBLE_EQ(u(3), -200);
  u << 100, -200, 50, 199;  // inside: untouched
  EXPECT_DOUBLE_EQ(limit_forces(u, u_max), 1.0);
  EXPECT_DOUBLE_EQ(u(1), -200);
  // a controller asked for far more than the rating stays at it
  const CarParameters p = test::table2();
  ImSmcController smc(analytic_as_identified(p, 0.005), kOutputs, p, 1e-3, 0.005, NoiseModel{}, point_sampled());
  Measurement y;
  y.a_com = 50;  // 5 g
  Forces f{};
  double peak = 0;
  for (int k = 0; k < 20; ++k) {
    smc.compute(y, f);
    for (int i = 0; i < kShoes; ++i) {
      EXPECT_LE(std::abs(f[i]), p.u_max[i] * (1 + 1e-12));
      peak = std::max(peak, std::abs(f[i]) / p.u_max[i]);
    }
  }
  EXPECT_NEAR(peak, 1.0, 1e-12);  // saturated, not merely small
}

TEST(Lqg, DesignIsStableAndBeatsPassiveOnTheModel) {
  const CarParameters p = test::table2();
  const DesignModel dm = analytic_design_model(p, 1e-3, 0.005);
  const LqgGains g = design_lqg(dm, LqrWeights{}, NoiseModel{});
  EXPECT_LT((dm.A - dm.Bu * g.K).eigenvalues().cwiseAbs().maxCoeff(), 1.0);
  EXPECT_LT((dm.A - dm.A * g.L * dm.C).eigenvalues().cwiseAbs().maxCoeff(), 1.0);
  LqgController c(dm, p, LqrWeights{}, NoiseModel{}, false, "lqg");
  Zero passive;
  EXPECT_LT(closed_loop_rms(c, p, 0.005, 5), 0.3 * closed_loop_rms(passive, p, 0.005, 5));
}

TEST(GaLqr, SameSeedSameWeightsAndBetterThanTheHandWeights) {
  const CarParameters p = test::table2();
  const DesignModel dm = analytic_design_model(p, 1e-3, 0.005);
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n(0, 1);
  Eigen::MatrixXd R(3000, 8);
  for (int k = 0; k < R.rows(); ++k)
    for (int i = 0; i < 4; ++i) R(k, i) = 1e-4 * n(rng), R(k, 4 + i) = 0;
  GaOptions o;  // the defaults: population 24, 20 generations
  o.warmup_s = 1;
  const GaResult a = tune_lqr_weights(dm, p.u_max, NoiseModel{}, R, o),
                 b = tune_lqr_weights(dm, p.u_max, NoiseModel{}, R, o);
  EXPECT_EQ(a.tuned.q, b.tuned.q);
  EXPECT_EQ(a.tuned.r, b.tuned.r);
  // the GA finds better weights than the hand ones on this record (not only as good:
  // the hand weights are in the first generation, so "no worse" would hold by construction)
  EXPECT_LT(a.cost, 0.97 * a.initial_cost);
  EXPECT_GT(a.evaluations, o.population);
  GaOptions other = o;
  other.seed = 2;
  const GaResult c = tune_lqr_weights(dm, p.u_max, NoiseModel{}, R, other);
  EXPECT_NE(c.tuned.q, a.tuned.q);  // the seed matters
  EXPECT_DOUBLE_EQ(a.cost, lqg_training_cost(dm, p.u_max, a.tuned, NoiseModel{}, R, o.seed + 101, o.warmup_s));
  GaOptions threaded = o;  // the training loop's costs on two threads: the same tuning, bit for bit
  threaded.threads = 2;
  const GaResult t = tune_lqr_weights(dm, p.u_max, NoiseModel{}, R, threaded);
  EXPECT_EQ(t.tuned.q, a.tuned.q);
  EXPECT_EQ(t.tuned.r, a.tuned.r);
  EXPECT_EQ(t.cost, a.cost);
  EXPECT_EQ(t.evaluations, a.evaluations);
}

}  // namespace
}  // namespace elevsim
