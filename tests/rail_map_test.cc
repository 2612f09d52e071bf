// im-smc-map on the engine: the rail at the rollers from a rail map, as a known
// input of IM-SMC's observer and equivalent control, against IM-SMC without it.
// The law's model is the analytic car, used as an identified one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "controllers/laws/im_smc_controller.h"
#include "plugin/engine_simulation.h"
#include "tests/analytic_identified.h"
#include "tests/mujoco_fixture.h"
#include "tests/test_models.h"

namespace elevsim {
namespace {

ImSmcController smc_on(const CarParameters& p, bool map, double feedforward = 0.25) {
  ImSmcOptions o;
  o.block_mean_outputs = false;  // the analytic model's outputs are point samples
  o.rail_map = map;
  o.map_feedforward = feedforward;
  return ImSmcController(test::analytic_as_identified(p, 0.002), test::kOutputs, p, 1e-3, 0.005, NoiseModel{}, o);
}

// RMS of the car's acceleration from `from` s on, host defaults (noise, 5 ms lag)
// and the map's default errors unless told
double a_com_rms(const EngineModel& e, Controller& c, const RailExcitation& rail, double from, double to,
                 RailMapOptions map = {}) {
  SimulationOptions o;
  o.duration_s = to;
  o.host.rail_map = map;
  return test::rms_between(simulate_engine(e, &c, rail, o), "a_com", from, to);  // the record ends before `to`
}

ENGINE_TEST(RailMap, SaysSoAndCutsTheCarAccelerationBelowImSmcWithoutIt) {
  for (const char* load : {"light", "heavy"}) {
    const EngineModel e = EngineModel::load("", {load});
    const auto rail = test::rail_for(e, 12, 3);
    ImSmcController plain = smc_on(e.parameters(), false), mapped = smc_on(e.parameters(), true);
    EXPECT_EQ(mapped.name(), "im-smc-map");
    EXPECT_TRUE(mapped.uses_rail_map());
    EXPECT_FALSE(plain.uses_rail_map());
    EXPECT_NE(mapped.sensors_used().find("rail map"), std::string::npos);
    const double r0 = a_com_rms(e, plain, *rail, 2, 12), r1 = a_com_rms(e, mapped, *rail, 2, 12);
    std::printf("%s: a_com rms %.5f im-smc, %.5f im-smc-map\n", load, r0, r1);
    EXPECT_LT(r1, 0.9 * r0) << load;
  }
}

ENGINE_TEST(RailMap, AMapRegisteredFarOffHelpsNoMore) {
  // 25 ms off either way (100 mm at 4 m/s): the mapped rail is another stretch of rail
  const EngineModel e = EngineModel::load("");
  const auto rail = test::rail_for(e, 12, 3);
  ImSmcController plain = smc_on(e.parameters(), false), mapped = smc_on(e.parameters(), true);
  const double r0 = a_com_rms(e, plain, *rail, 2, 12), good = a_com_rms(e, mapped, *rail, 2, 12);
  for (double shift : {0.025, -0.025}) {
    const double off = a_com_rms(e, mapped, *rail, 2, 12, {shift, 2e-5, 1});
    std::printf("a_com rms %.5f im-smc, %.5f map, %.5f map %+.0f ms off\n", r0, good, off, 1e3 * shift);
    EXPECT_GT(off, 0.95 * r0) << shift;
    EXPECT_GT(off, 1.1 * good) << shift;
  }
}

ENGINE_TEST(RailMap, TheAdaptiveLawAndTheLagFreeLawUseTheMapToo) {
  // the rail's gains Kr are interpolated with the rest of the adaptive law, and
  // built from the lag-free model when law_with_lag = 0
  const EngineModel light = EngineModel::load(""), heavy = EngineModel::load("", {"heavy"});
  const CarParameters &pl = light.parameters(), &ph = heavy.parameters();
  const auto rail = test::rail_for(heavy, 12, 4);
  for (bool with_lag : {true, false}) {
    auto make = [&](bool map) {
      ImSmcOptions o;
      o.block_mean_outputs = false;
      o.law_with_lag = with_lag;
      o.adapt = with_lag;  // the adaptive law once, the lag-free law once
      o.model_mass_kg = pl.m_c;
      o.model_inertia_kgm2 = pl.I_c;
      o.rail_map = map;
      return ImSmcController(test::analytic_as_identified(pl, 0.002), test::kOutputs, ph, 1e-3, 0.005, NoiseModel{}, o);
    };
    ImSmcController plain = make(false), mapped = make(true);
    const double r0 = a_com_rms(heavy, plain, *rail, 4, 12), r1 = a_com_rms(heavy, mapped, *rail, 4, 12);
    std::printf("%s: a_com rms %.5f im-smc, %.5f im-smc-map\n", with_lag ? "adaptive" : "lag-free law", r0, r1);
    EXPECT_TRUE(std::isfinite(r1));
    // the lag-free law is the weaker one (0.007 against 0.0017 m/s^2), and the map helps it less
    EXPECT_LT(r1, (with_lag ? 0.95 : 0.99) * r0) << (with_lag ? "adaptive" : "lag-free law");
    if (with_lag) {
      EXPECT_NE(mapped.design_load().mass, 1.0);  // the law did move to the heavy car
    }
  }
}

}  // namespace
}  // namespace elevsim
