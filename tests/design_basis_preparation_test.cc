// The preparation on each design basis (cases/controller_preparation): on the
// identified basis lqg, ga-lqr and ga-smc take IM-SMC's identified model, one
// identification per car, and the GA tunes ga-lqr and ga-smc in closed loop
// with the model they are designed on; the training costs the preparation
// reports are recomputed here on each basis's model.
#include <gtest/gtest.h>

#include <cmath>

#include "cases/controller_preparation.h"
#include "common/input_error.h"
#include "controllers/laws/im_smc_controller.h"
#include "controllers/model/design_basis.h"
#include "controllers/tuning/ga_lqr_tuning.h"
#include "controllers/tuning/ga_smc_tuning.h"
#include "tests/mujoco_fixture.h"

namespace elevsim {
namespace {

// a small GA budget: the tests check where the GA's cost is computed, not how well it tunes
PreparationOptions small_budget() {
  PreparationOptions prep;
  prep.ga.population = 4;
  prep.ga.generations = 1;
  prep.training_duration_s = 4;
  return prep;
}

// the training rail at the rollers as the preparation's GA reads it: on the rail seed + 1000
Eigen::MatrixXd training_record(const EngineModel& engine, RailOptions rail, double duration_s, double dt) {
  rail.seed += kTrainingSeedOffset;
  return training_rail(rail, engine, duration_s, dt);
}

RailOptions rail_of_seed(uint64_t seed) {
  RailOptions r;
  r.seed = seed;
  return r;
}

ControllerSetup on_basis(ControllerSetup s, DesignBasis b) {
  s.design_basis = b;
  return s;
}

ENGINE_TEST(DesignBasisPreparation, GaLqrAndGaSmcAreTunedOnTheIdentifiedModelTheyAreDesignedOn) {
  const EngineModel engine = EngineModel::load("");
  const CarParameters& p = engine.parameters();
  const RailOptions rail = rail_of_seed(5);
  const PreparationOptions prep = small_budget();
  const ControlOptions control;  // --design-model identified, the default
  ASSERT_EQ(control.design_model, DesignBasis::Identified);
  int identifications = 0;
  const ProgressReports count = [&](const std::string& label) {
    if (label.rfind("identifying", 0) == 0) ++identifications;
    return ProgressReport([](double) {});
  };
  SharedPreparation shared;
  const PreparedController lqg = shared.prepare("lqg", engine, control, rail, prep, count);
  const PreparedController lqr = shared.prepare("ga-lqr", engine, control, rail, prep, count);
  const PreparedController smc = shared.prepare("ga-smc", engine, control, rail, prep, count);
  const PreparedController im = shared.prepare("im-smc", engine, control, rail, prep, count);
  EXPECT_EQ(identifications, 1);  // one identification for the car, shared
  for (const PreparedController* c : {&lqg, &lqr, &smc}) {
    ASSERT_TRUE(c->setup.identified);
    EXPECT_EQ(c->setup.design_basis, DesignBasis::Identified);
    EXPECT_EQ(c->setup.identified->A, im.setup.identified->A);  // IM-SMC's model
    EXPECT_EQ(c->report["identified"], im.report["identified"]);
  }
  EXPECT_EQ(lqr.report["training"]["design_model"], "identified");
  EXPECT_EQ(smc.report["smc_training"]["design_model"], "identified");

  const Eigen::MatrixXd R = training_record(engine, rail, prep.training_duration_s, lqr.setup.control_period_s);
  const uint64_t noise_seed = rail.seed + 101;  // the GA's seed is the rail's
  const DesignModel id = basis_design_model(p, lqr.setup);
  const DesignModel an = basis_design_model(p, on_basis(lqr.setup, DesignBasis::Analytic));
  ASSERT_NE(id.states(), 0);

  // GA-LQR: the reported cost of its tuned weights is their LQG's cost on the identified model
  const double lqr_id = lqg_training_cost(id, p.u_max, lqr.setup.tuned.get<LqrWeights>(), lqr.setup.noise, R,
                                          noise_seed, prep.ga.warmup_s);
  const double lqr_an = lqg_training_cost(an, p.u_max, lqr.setup.tuned.get<LqrWeights>(), lqr.setup.noise, R,
                                          noise_seed, prep.ga.warmup_s);
  ASSERT_TRUE(std::isfinite(lqr_id));
  EXPECT_NEAR(lqr.report["training"]["cost_m_s2"].get<double>(), lqr_id, 1e-12 * lqr_id);
  // the other basis's loop would have given another cost: since the identified
  // model is read in step with the car the two loops agree to about 1e-3
  // (docs/identification.md), still a million times the match above
  EXPECT_GT(std::abs(lqr_an - lqr_id), 1e-6 * lqr_id);

  // GA-SMC: the tuned law in closed loop with the identified model
  const SmcFactory make = [&](const ImSmcOptions& o) {
    ControllerSetup t = smc.setup;
    t.hand.set(o);
    t.hand.at<ImSmcOptions>().adapt = false;
    return make_controller("im-smc", p, t);
  };
  ASSERT_TRUE(smc.setup.tuned.find<ImSmcOptions>());
  const double smc_id = smc_training_cost(make, smc.setup.tuned.get<ImSmcOptions>(), id, p.u_max, smc.setup.noise, R,
                                          noise_seed, prep.ga.warmup_s);
  const double smc_an = smc_training_cost(make, smc.setup.tuned.get<ImSmcOptions>(), an, p.u_max, smc.setup.noise, R,
                                          noise_seed, prep.ga.warmup_s);
  ASSERT_TRUE(std::isfinite(smc_id));
  EXPECT_NEAR(smc.report["smc_training"]["cost_m_s2"].get<double>(), smc_id, 1e-12 * smc_id);
  EXPECT_GT(std::abs(smc_an - smc_id), 1e-6 * smc_id);  // measured 2.3e-4
}

ENGINE_TEST(DesignBasisPreparation, OnTheAnalyticBasisGaLqrIsTunedOnTheAnalyticCarWithoutAnIdentification) {
  const EngineModel engine = EngineModel::load("");
  const CarParameters& p = engine.parameters();
  const RailOptions rail = rail_of_seed(5);
  const PreparationOptions prep = small_budget();
  ControlOptions control;
  control.design_model = DesignBasis::Analytic;
  const PreparedController lqg = prepare_controller("lqg", engine, control, rail, prep);
  const PreparedController lqr = prepare_controller("ga-lqr", engine, control, rail, prep);
  EXPECT_FALSE(lqg.setup.identified);
  EXPECT_FALSE(lqr.setup.identified);
  EXPECT_TRUE(lqg.report.empty());
  EXPECT_FALSE(lqr.report.contains("identified"));
  EXPECT_EQ(lqr.report["training"]["design_model"], "analytic");
  const Eigen::MatrixXd R = training_record(engine, rail, prep.training_duration_s, lqr.setup.control_period_s);
  const DesignModel an = analytic_design_model(p, lqr.setup.control_period_s, lqr.setup.actuator_lag_s);
  const double c = lqg_training_cost(an, p.u_max, lqr.setup.tuned.get<LqrWeights>(), lqr.setup.noise, R,
                                     rail.seed + 101, prep.ga.warmup_s);
  EXPECT_NEAR(lqr.report["training"]["cost_m_s2"].get<double>(), c, 1e-12 * c);
}

}  // namespace
}  // namespace elevsim
