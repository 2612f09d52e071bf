// A run the engine cannot integrate is an error, never a result: the stability
// precheck refuses a timestep too long for the car's stiffest mode, and without
// it the divergence itself (MuJoCo's reset of the state) stops the run.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "controllers/laws/passive_controller.h"
#include "controllers/model/car_state_space.h"
#include "controllers/model/integrator_stability.h"
#include "plugin/engine_simulation.h"
#include "tests/mujoco_fixture.h"
#include "tests/test_models.h"

namespace elevsim {
namespace {

// the stiffest mode of the car (Hz) from the eigenvalues of its analytic model
double stiffest_hz(const EngineModel& e) {
  return check_integrator_stability(make_state_space(e.parameters()).A, e.timestep(), Integrator::Rk4).stiffest_hz;
}

ENGINE_TEST(Divergence, TheBuiltInCarIsWellInsideRk4sRegionAtItsTimestep) {
  const EngineModel e = EngineModel::load("");
  EXPECT_NO_THROW(check_timestep_stability(e));
  // the roller-on-rail mode, near sqrt((k1 + k2) / m_r) / 2 pi, is the stiffest
  const auto& p = e.parameters();
  const double roller_hz = std::sqrt((p.k1[0] + p.k2[0]) / p.m_r[0]) / (2 * std::numbers::pi);
  EXPECT_NEAR(stiffest_hz(e), roller_hz, 0.05 * roller_hz);
  EXPECT_LT(stiffest_hz(e), 2 * std::numbers::sqrt2 / (2 * std::numbers::pi * e.timestep()) / 10);
}

ENGINE_TEST(Divergence, PrecheckRefusesACarTooLightForTheTimestepAndNamesTheMode) {
  const EngineModel e = EngineModel::load("", {"light", 1e-9, 0});
  try {
    check_timestep_stability(e);
    FAIL() << "a 1e-9 kg car passed the precheck";
  } catch (const SimulationError& err) {
    const std::string m = err.what();
    EXPECT_NE(m.find("too long for the car's stiffest mode"), std::string::npos) << m;
    char hz[32];
    std::snprintf(hz, sizeof hz, "%.4g Hz", stiffest_hz(e));
    EXPECT_NE(m.find(hz), std::string::npos) << m << " lacks " << hz;
  }
}

ENGINE_TEST(Divergence, WithoutThePrecheckTheResetIsCaughtAndNoRowIsAResult) {
  const EngineModel e = EngineModel::load("", {"light", 1e-9, 0});
  const auto rail = test::rail_for(e, 2, 1);
  PassiveController passive;
  SimulationOptions so;
  so.duration_s = 2;
  so.check_stability = false;
  test::ExpectEngineWarning w("unstable");  // MuJoCo's "... The simulation is unstable."
  EXPECT_THROW(simulate_engine(e, &passive, *rail, so), SimulationError);
}

ENGINE_TEST(Divergence, ACarPushedBeyondItsBoundsStops) {
  // the same run with a bound tighter than the rollers' travel against the car
  const EngineModel e = EngineModel::load("");
  const auto rail = test::rail_for(e, 3, 1);
  PassiveController passive;
  SimulationOptions so;
  so.duration_s = 3;
  so.bounds.gap_m = 1e-6;
  try {
    simulate_engine(e, &passive, *rail, so);
    FAIL() << "no bound was crossed";
  } catch (const SimulationError& err) {
    EXPECT_NE(std::string(err.what()).find("a roller's gap to the car"), std::string::npos) << err.what();
  }
  so.bounds = {};
  EXPECT_NO_THROW(simulate_engine(e, &passive, *rail, so));
}

}  // namespace
}  // namespace elevsim
