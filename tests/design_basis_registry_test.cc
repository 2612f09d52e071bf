// The design basis reaches every model-based controller the registry builds:
// lqg and ga-lqr designed on the setup's identified model are the LQG of the
// car that model describes, not of the car they run on; the oracle stays on
// the analytic model; and on the identified model of the car itself both
// bases agree.
#include <gtest/gtest.h>

#include <random>

#include "controllers/controller_registry.h"
#include "controllers/identification/model_resampling.h"
#include "controllers/laws/lqg_controller.h"
#include "controllers/model/design_basis.h"
#include "tests/analytic_identified.h"
#include "tests/test_parameters.h"

namespace elevsim {
namespace {

double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).norm() / b.norm(); }

// a setup on `basis` whose identified model is the analytic car `described`
// (point samples at 2 ms, as IM-SMC's experiment records), the rail rate left
// out of the filters' noise (an identified model takes x_r alone)
ControllerSetup setup_on(DesignBasis basis, const CarParameters& described) {
  ControllerSetup s;
  s.design_basis = basis;
  s.identified = test::analytic_as_identified(described, 0.002);
  s.identified_outputs = test::kOutputs;
  s.identified_reading.block_mean_outputs = false;
  s.noise.rail_rate_rms_mps = 0;
  s.tuned.set(LqrWeights{});  // ga-lqr's weights as if its GA had kept the hand weights
  return s;
}

const LqgGains& gains_of(const Controller& c) {
  const auto* lqg = dynamic_cast<const LqgController*>(&c);
  if (!lqg) throw std::logic_error(c.name() + " is not an LqgController");
  return lqg->gains();
}

CarParameters heavier(CarParameters p) {  // the rated load on: 1.5 times the mass and inertia
  p.m_c *= 1.5;
  p.I_c *= 1.5;
  return p;
}

TEST(DesignBasisRegistry, LqgAndGaLqrOnAnIdentifiedHeavierCarAreTheHeavierCarsAnalyticLqg) {
  const CarParameters p = test::table2(), h = heavier(p);
  const ControllerSetup id = setup_on(DesignBasis::Identified, h), an = setup_on(DesignBasis::Analytic, h);
  // the independent computation: the analytic design of the car the model describes
  const LqgGains want =
      design_lqg(analytic_design_model(h, an.control_period_s, an.actuator_lag_s), an.hand.get<LqrWeights>(), an.noise);
  const LqgGains nominal =
      design_lqg(analytic_design_model(p, an.control_period_s, an.actuator_lag_s), an.hand.get<LqrWeights>(), an.noise);
  ASSERT_GT(relative(want.K, nominal.K), 1e-2);  // the two cars' gains differ, so the test can tell them apart
  for (const char* name : {"lqg", "ga-lqr"}) {
    const auto on_id = make_controller(name, p, id), on_an = make_controller(name, p, an);
    EXPECT_LT(relative(gains_of(*on_id).K, want.K), 1e-5) << name;
    EXPECT_LT(relative(gains_of(*on_id).L, want.L), 1e-4) << name;
    // the analytic basis ignores the identified model: the car it runs on
    EXPECT_EQ(gains_of(*on_an).K, nominal.K) << name;
    EXPECT_EQ(gains_of(*on_an).L, nominal.L) << name;
  }
}

TEST(DesignBasisRegistry, TheBasisChangesTheCommandForTheSameMeasurements) {
  const CarParameters p = test::table2(), h = heavier(p);
  const auto on_id = make_controller("lqg", p, setup_on(DesignBasis::Identified, h));
  const auto on_an = make_controller("lqg", p, setup_on(DesignBasis::Analytic, h));
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0, 1);
  double diff = 0, size = 0;
  for (int k = 0; k < 200; ++k) {
    Measurement m;
    m.t = k * 1e-3;
    m.a_com = m.a_com_2 = 0.03 * n(rng);
    m.a_floor = m.a_floor_2 = 0.03 * n(rng);
    m.theta = 1e-5 * n(rng);
    m.theta_dot = 1e-4 * n(rng);
    for (int i = 0; i < kShoes; ++i) m.gap[i] = 1e-4 * n(rng);
    Forces fi{}, fa{};
    on_id->compute(m, fi);
    on_an->compute(m, fa);
    for (int i = 0; i < kShoes; ++i) diff += (fi[i] - fa[i]) * (fi[i] - fa[i]), size += fa[i] * fa[i];
  }
  ASSERT_GT(size, 0.0);
  EXPECT_GT(std::sqrt(diff / size), 1e-2);
}

TEST(DesignBasisRegistry, OnTheIdentifiedModelOfTheCarItselfBothBasesGiveTheSameLqg) {
  const CarParameters p = test::table2();
  for (const char* name : {"lqg", "ga-lqr"}) {
    const auto on_id = make_controller(name, p, setup_on(DesignBasis::Identified, p));
    const auto on_an = make_controller(name, p, setup_on(DesignBasis::Analytic, p));
    EXPECT_LT(relative(gains_of(*on_id).K, gains_of(*on_an).K), 1e-5) << name;
    EXPECT_LT(relative(gains_of(*on_id).L, gains_of(*on_an).L), 1e-4) << name;
  }
}

TEST(DesignBasisRegistry, GaLqrWithoutTunedWeightsIsRefusedAndReadsThemWhenGiven) {
  const CarParameters p = test::table2();
  ControllerSetup s = setup_on(DesignBasis::Analytic, p);
  s.tuned = LawParameters{};
  EXPECT_THROW(make_controller("ga-lqr", p, s), std::invalid_argument);  // no tuned weights, no controller
  LqrWeights tuned;
  tuned.r *= 100;
  s.tuned.set(tuned);
  const LqgGains want = design_lqg(analytic_design_model(p, s.control_period_s, s.actuator_lag_s), tuned, s.noise);
  EXPECT_EQ(gains_of(*make_controller("ga-lqr", p, s)).K, want.K);
  EXPECT_NE(gains_of(*make_controller("lqg", p, s)).K, want.K);  // lqg keeps the hand weights
}

TEST(DesignBasisRegistry, TheOracleStaysOnTheAnalyticModel) {
  const CarParameters p = test::table2();
  const auto on_id = make_controller("lqr-oracle", p, setup_on(DesignBasis::Identified, heavier(p)));
  const auto on_an = make_controller("lqr-oracle", p, setup_on(DesignBasis::Analytic, heavier(p)));
  EXPECT_EQ(gains_of(*on_id).K, gains_of(*on_an).K);
}

TEST(DesignBasisRegistry, TheIdentifiedBasisWithoutAModelIsRefused) {
  ControllerSetup s;
  s.design_basis = DesignBasis::Identified;
  EXPECT_THROW(make_controller("lqg", test::table2(), s), std::invalid_argument);
  EXPECT_NO_THROW(make_controller("lqr-oracle", test::table2(), s));
}

TEST(DesignBasisRegistry, BlockMeanOutputsAreCorrectedAsImSmcCorrectsThem) {
  const CarParameters p = test::table2();
  ControllerSetup s = setup_on(DesignBasis::Identified, p);
  s.identified_reading.block_mean_outputs = true;
  s.identified_reading.block_mean_subsample_s = 1e-3;
  const ContinuousModel cm = to_continuous(*s.identified);
  const DesignModel want = identified_design_model(with_point_sampled_outputs(cm, 0.002, 1e-3), test::kOutputs, p,
                                                   s.control_period_s, s.actuator_lag_s);
  const DesignModel point = identified_design_model(cm, test::kOutputs, p, s.control_period_s, s.actuator_lag_s);
  const DesignModel got = basis_design_model(p, s);
  ASSERT_GT(relative(want.C, point.C), 1e-4);  // the correction is visible at 2 ms
  EXPECT_LT(relative(got.C, want.C), 1e-12);
}

TEST(DesignBasisRegistry, TheEntriesThatNeedTheCarIdentifiedFollowTheBasis) {
  for (const auto& e : controller_entries()) {
    const bool analytic = needs_identified_model(e, DesignBasis::Analytic);
    const bool identified = needs_identified_model(e, DesignBasis::Identified);
    EXPECT_EQ(analytic, e.needs_identified_model) << e.name;
    EXPECT_EQ(identified, e.needs_identified_model || e.uses_design_basis) << e.name;
  }
  for (const char* name : {"lqg", "ga-lqr", "ga-smc"}) EXPECT_TRUE(controller_entry(name).uses_design_basis) << name;
  for (const char* name : {"lqr-oracle", "im-smc", "passive"})
    EXPECT_FALSE(controller_entry(name).uses_design_basis) << name;
}

}  // namespace
}  // namespace elevsim
