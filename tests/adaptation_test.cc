// Adaptive IM-SMC on the engine (--adapt on, and im-smc-adaptive): the car's mass and inertia estimated inside the
// control callback (CarBodyEstimator), and the law moved to the estimated load.
// The law's model is the analytic light car, used as an identified one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>

#include "common/input_error.h"
#include "controllers/estimators/lifted_load_estimator.h"
#include "controllers/identification/excitation_controller.h"
#include "controllers/laws/im_smc_adaptive.h"
#include "controllers/laws/im_smc_controller.h"
#include "plugin/engine_simulation.h"
#include "tests/analytic_identified.h"
#include "tests/mujoco_fixture.h"
#include "tests/test_models.h"

namespace elevsim {
namespace {

// IM-SMC on the analytic model of `design`, adaptive or not
ImSmcController smc_for(const CarParameters& design, const CarParameters& plant, bool adapt) {
  ImSmcOptions o;
  o.block_mean_outputs = false;  // the analytic model's outputs are point samples
  o.adapt = adapt;
  o.model_mass_kg = design.m_c;
  o.model_inertia_kgm2 = design.I_c;
  CarParameters p = plant;  // the running car's k1, c1, h_i and limits (its mass is not used)
  return ImSmcController(test::analytic_as_identified(design, 0.002), test::kOutputs, p, 1e-3, 0.005, NoiseModel{}, o);
}

// im-smc-adaptive on the analytic model of `design` (its body rows identified
// online, or with `lifted` the whole lifted model)
ImSmcAdaptiveController adaptive_for(const CarParameters& design, const CarParameters& plant, bool lifted = false) {
  ImSmcOptions o;
  o.block_mean_outputs = false;
  o.model_mass_kg = design.m_c;
  o.model_inertia_kgm2 = design.I_c;
  o.adaptive_lifted = lifted;
  return ImSmcAdaptiveController(test::analytic_as_identified(design, 0.002), test::kOutputs, plant, 1e-3, 0.005,
                                 NoiseModel{}, o);
}

using test::mean_between;
using test::rms_between;

// the adaptation's estimates recorded with the run (the controller's diagnostics)
SimulationOptions with_estimates(const Controller& c, double duration) {
  SimulationOptions o;  // host defaults: sensor noise on, 5 ms lag, 1 kHz
  o.duration_s = duration;
  for (const DiagnosticColumn& d : c.diagnostic_columns()) o.extra.push_back({d.name, d.value});
  return o;
}

ENGINE_TEST(Adaptation, TheAdaptiveLawReportsItsEstimatesAsDiagnostics) {
  const EngineModel light = EngineModel::load("");
  const CarParameters& p = light.parameters();
  const ImSmcController adaptive = smc_for(p, p, true), fixed = smc_for(p, p, false);
  std::vector<std::string> names;
  for (const DiagnosticColumn& d : adaptive.diagnostic_columns()) names.push_back(d.name);
  EXPECT_EQ(names, (std::vector<std::string>{"m_c_estimate", "I_c_estimate"}));
  EXPECT_EQ(adaptive.diagnostics_key(), "adaptation");
  const std::vector<DiagnosticValue> values = adaptive.diagnostic_values();
  ASSERT_EQ(values.size(), 6u);
  EXPECT_EQ(values[0].key, "model_car_mass_kg");
  EXPECT_EQ(values[0].value, p.m_c);
  // without adaptation: nothing beyond the engine's record
  EXPECT_TRUE(fixed.diagnostic_columns().empty());
  EXPECT_TRUE(fixed.diagnostics_key().empty());
  EXPECT_TRUE(fixed.diagnostic_values().empty());
}

ENGINE_TEST(Adaptation, ALightCarModelOnTheHeavyCarFindsItsLoadAndControlsAsTheHeavyDesign) {
  const EngineModel light = EngineModel::load(""), heavy = EngineModel::load("", {"heavy"});
  const CarParameters &pl = light.parameters(), &ph = heavy.parameters();
  const auto rail = test::rail_for(heavy, 20, 5);
  ImSmcController adaptive = smc_for(pl, ph, true), own = smc_for(ph, ph, false);
  const Table ta = simulate_engine(heavy, &adaptive, *rail, with_estimates(adaptive, 20));
  const Table to = simulate_engine(heavy, &own, *rail, with_estimates(own, 20));
  // the estimates, from 2000 kg and 4048 kg m^2, within 3% of the heavy car's
  EXPECT_NEAR(mean_between(ta, "m_c_estimate", 10, 20), ph.m_c, 0.03 * ph.m_c);
  EXPECT_NEAR(mean_between(ta, "I_c_estimate", 10, 20), ph.I_c, 0.03 * ph.I_c);
  EXPECT_NEAR(adaptive.design_load().mass, ph.m_c / pl.m_c, 0.05 * ph.m_c / pl.m_c);
  // and the car's acceleration within 10% of the law designed on the heavy car
  const double ra = rms_between(ta, "a_com", 10, 20), ro = rms_between(to, "a_com", 10, 20);
  EXPECT_LT(ra, 1.10 * ro) << ra << " against " << ro;
  std::printf("estimates %.0f kg, %.0f kg m^2; a_com rms %.5f adaptive, %.5f heavy design\n",
              mean_between(ta, "m_c_estimate", 10, 20), mean_between(ta, "I_c_estimate", 10, 20), ra, ro);
  EXPECT_EQ(to.names.size() + 2, ta.names.size());  // the estimates were recorded
}

ENGINE_TEST(Adaptation, TracksALightToHeavyLoadChangeWithinFiveSeconds) {
  const EngineModel light = EngineModel::load(""), heavy = EngineModel::load("", {"heavy"});
  const CarParameters &pl = light.parameters(), &ph = heavy.parameters();
  const auto rail = test::rail_for(light, 16, 6);
  ImSmcController c = smc_for(pl, pl, true);
  SimulationOptions o = with_estimates(c, 16);
  o.load_change = {8.0, ph.m_c, ph.I_c};
  const Table t = simulate_engine(light, &c, *rail, o);
  // before the change: the light car, within 3%
  EXPECT_NEAR(mean_between(t, "m_c_estimate", 4, 8), pl.m_c, 0.03 * pl.m_c);
  EXPECT_NEAR(mean_between(t, "I_c_estimate", 4, 8), pl.I_c, 0.03 * pl.I_c);
  // the estimate is not told: just after the change it still reads near the light car
  EXPECT_LT(mean_between(t, "m_c_estimate", 8.0, 8.1), 1.1 * pl.m_c);
  // from 5 s after the change on: the heavy car, within 5%
  EXPECT_NEAR(mean_between(t, "m_c_estimate", 13, 16), ph.m_c, 0.05 * ph.m_c);
  EXPECT_NEAR(mean_between(t, "I_c_estimate", 13, 16), ph.I_c, 0.05 * ph.I_c);
  std::printf("estimates: %.0f kg %.0f kg m^2 before, %.0f kg %.0f kg m^2 from 5 s after\n",
              mean_between(t, "m_c_estimate", 4, 8), mean_between(t, "I_c_estimate", 4, 8),
              mean_between(t, "m_c_estimate", 13, 16), mean_between(t, "I_c_estimate", 13, 16));
}

// the paper's adaptive law after a change of load: its identification sees the
// change, its law follows in bounded steps, and the car is then controlled as
// well as by the law designed on the loaded car
ENGINE_TEST(AdaptiveImSmc, FollowsALightToHeavyLoadChangeInBoundedStepsAndControlsAsTheHeavyDesign) {
  const EngineModel light = EngineModel::load(""), heavy = EngineModel::load("", {"heavy"});
  const CarParameters &pl = light.parameters(), &ph = heavy.parameters();
  const auto rail = test::rail_for(light, 36, 6);
  ImSmcAdaptiveController c = adaptive_for(pl, pl);
  ImSmcController fixed = smc_for(pl, pl, false), own = smc_for(ph, ph, false);
  SimulationOptions o = with_estimates(c, 36);
  o.load_change = {8.0, ph.m_c, ph.I_c};
  const Table t = simulate_engine(light, &c, *rail, o);
  const Table tf = simulate_engine(light, &fixed, *rail, o);
  // the heavy car's own design over the same rail, from the start
  SimulationOptions oh = with_estimates(own, 36);
  const Table th = simulate_engine(heavy, &own, *rail, oh);
  // before the change the law stays near the model car; 20 s after, the estimate
  // (8 s of memory) and the law are within 5 % of the heavy car
  EXPECT_NEAR(mean_between(t, "design_mass_ratio", 6, 8), 1.0, 0.05);
  EXPECT_NEAR(mean_between(t, "m_c_estimate", 28, 36), ph.m_c, 0.05 * ph.m_c);
  EXPECT_NEAR(mean_between(t, "I_c_estimate", 28, 36), ph.I_c, 0.05 * ph.I_c);
  EXPECT_NEAR(c.design_load().mass, ph.m_c / pl.m_c, 0.05 * ph.m_c / pl.m_c);
  EXPECT_GT(c.moves(), 0);
  // bounded steps: the design load moves by at most the step per update (50 ms)
  const std::vector<double>& r = t.column("design_mass_ratio");
  double largest = 0;
  for (size_t k = 50; k < r.size(); k += 50) largest = std::max(largest, std::abs(std::log(r[k] / r[k - 50])));
  EXPECT_LE(largest, std::log(1 + c.options().adaptive_max_step) + 1e-12);
  EXPECT_GT(largest, 0.5 * std::log(1 + c.options().adaptive_max_step));  // it did move at its bound
  // after the change: the car's acceleration within 5 % of the heavy car's own design
  const double ra = rms_between(t, "a_com", 20, 36), rf = rms_between(tf, "a_com", 20, 36),
               rh = rms_between(th, "a_com", 20, 36);
  EXPECT_LT(ra, 1.05 * rh) << ra << " against " << rh;
  std::printf("a_com rms 20-36 s: adaptive %.5f, fixed light design %.5f, heavy design %.5f; estimate %.0f kg\n", ra,
              rf, rh, mean_between(t, "m_c_estimate", 28, 36));
}

// safeguards: a car that is not excited (straight rails) moves nothing and the
// law falls back to the commissioned model
ENGINE_TEST(AdaptiveImSmc, WithoutExcitationTheLawStaysOnTheCommissionedModel) {
  const EngineModel light = EngineModel::load("");
  const CarParameters& p = light.parameters();
  const auto straight = test::rail_for(light, 8, 1, "none");
  ImSmcAdaptiveController c = adaptive_for(p, p);
  const Table t = simulate_engine(light, &c, *straight, with_estimates(c, 8));
  EXPECT_EQ(c.moves(), 0);
  EXPECT_GT(c.fallbacks(), 0);
  EXPECT_EQ(c.design_load().mass, 1.0);
  EXPECT_EQ(c.design_load().inertia, 1.0);
  EXPECT_EQ(mean_between(t, "adaptation_excited", 1, 8), 0.0);
  EXPECT_LT(c.excitation()[0], 0.5 * c.options().adaptive_min_excitation);
}

// the lifted model's first block row, identified online from an open-loop
// excitation (no feedback): its force columns are the car's inverse mass and
// inertia, within 2 %
ENGINE_TEST(AdaptiveImSmc, TheLiftedModelOfAnOpenLoopExperimentGivesTheCarsMassAndInertia) {
  for (const char* load : {"light", "heavy"}) {
    const EngineModel e = EngineModel::load("", {load});
    const CarParameters& p = e.parameters();
    const auto rail = test::rail_for(e, 20, 3);
    struct Watch final : Controller {
      ExcitationController prbs{ExcitationController::Kind::Prbs, 100.0, 5};
      LiftedLoadEstimator id;
      explicit Watch(const CarParameters& p) : id(p, 2000, 4048, 1e-3) {}
      std::string name() const override { return "prbs"; }
      std::string sensors_used() const override { return "force sensors, gaps, second accelerometer pair"; }
      void reset() override {
        prbs.reset();
        id.reset();
      }
      void compute(const Measurement& y, Forces& u) override {
        prbs.compute(y, u);
        id.update(y);
      }
    } w(p);
    SimulationOptions o;
    o.duration_s = 20;
    simulate_engine(e, &w, *rail, o);
    const LoadOverModel l = w.id.load_over_model();
    EXPECT_GT(w.id.excitation()[0], ImSmcOptions{}.adaptive_min_excitation);
    EXPECT_GT(w.id.excitation()[1], ImSmcOptions{}.adaptive_min_excitation);
    EXPECT_NEAR(2000 * l.mass, p.m_c, 0.02 * p.m_c) << load;
    EXPECT_NEAR(4048 * l.inertia, p.I_c, 0.02 * p.I_c) << load;
    std::printf("%s car: %.0f kg (%.0f), %.0f kg m^2 (%.0f)\n", load, 2000 * l.mass, p.m_c, 4048 * l.inertia, p.I_c);
  }
}

ENGINE_TEST(Adaptation, ALoadChangeNeedsAPositiveMassAndLeavesTheSharedModelAlone) {
  const EngineModel light = EngineModel::load("");
  const auto rail = test::rail_for(light, 1, 1);
  SimulationOptions o;
  o.duration_s = 1;
  o.load_change = {0.5, -1, 100};
  EXPECT_THROW(simulate_engine(light, nullptr, *rail, o), InputError);
  o.load_change = {1.5, 3000, 6072};  // after the end of the run
  EXPECT_THROW(simulate_engine(light, nullptr, *rail, o), InputError);
  // on straight rails, a car pushed by its actuators: the change shows in its acceleration
  const int car = light.idx().car_body;
  const double I0 = light.model()->body_inertia[3 * car + 1];
  const auto straight = test::rail_for(light, 1, 1, "none");
  struct Push final : Controller {
    std::string name() const override { return "push"; }
    std::string sensors_used() const override { return "none"; }
    void reset() override {}
    void compute(const Measurement&, Forces& u) override { u.fill(100.0); }
  } push;
  o.host.actuator_lag_s = 0;
  o.load_change = {0.5, 4000, 8096};
  const Table changed = simulate_engine(light, &push, *straight, o);
  o.load_change = {};
  const Table same = simulate_engine(light, &push, *straight, o);
  auto a_at = [](const Table& t, double time) { return t.column("a_com")[std::lround(time * 1000)]; };
  EXPECT_EQ(a_at(changed, 0.3), a_at(same, 0.3));    // before the change: the same run
  EXPECT_NE(a_at(changed, 0.7), a_at(same, 0.7));    // after it: another car
  EXPECT_EQ(light.model()->body_mass[car], 2000.0);  // the shared model is untouched
  EXPECT_EQ(light.model()->body_inertia[3 * car + 1], I0);
}

}  // namespace
}  // namespace elevsim
