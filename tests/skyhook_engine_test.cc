// Skyhook on the engine car: with the host's sensor noise, lag and force limit,
// it damps the car below the passive car on the same rail; with the `typical`
// inclinometer, which reads the lateral acceleration, the gyro-based gravity
// correction keeps that damping and the inclinometer's alone loses most of it.
#include <gtest/gtest.h>

#include <cmath>

#include "controllers/controller_registry.h"
#include "controllers/instrumentation.h"
#include "controllers/laws/passive_controller.h"
#include "controllers/laws/skyhook_controller.h"
#include "plugin/engine_simulation.h"
#include "tests/mujoco_fixture.h"
#include "tests/test_models.h"

namespace elevsim {
namespace {

double rms_after(const Table& t, const std::string& c, double from) { return test::rms_between(t, c, from, 1e9); }

ENGINE_TEST(SkyhookEngine, DampsTheCarBelowThePassiveCarOnTheSameRail) {
  const EngineModel e = EngineModel::load("");
  const auto rail = test::rail_for(e, 12, 3);
  SimulationOptions so;
  so.duration_s = 12;
  PassiveController passive;
  const Table p = simulate_engine(e, &passive, *rail, so);
  auto sky = make_controller("skyhook", e.parameters());
  const Table s = simulate_engine(e, sky.get(), *rail, so);
  const double a_p = rms_after(p, "a_com", 2), a_s = rms_after(s, "a_com", 2);
  const double t_p = rms_after(p, "theta_ddot", 2), t_s = rms_after(s, "theta_ddot", 2);
  // measured on this seed: 0.0177 against 0.0215 rad/s^2 in tilt (the hand gains, about
  // 0.3 of critical near the body modes, leave the roller band to the passive dampers)
  EXPECT_LT(a_s, 0.8 * a_p) << a_s << " vs " << a_p;
  EXPECT_LT(t_s, 0.9 * t_p) << t_s << " vs " << t_p;
  // and it pushes against the motion: force and power are spent
  EXPECT_GT(rms_after(s, "u1", 2), 1.0);
}

ENGINE_TEST(SkyhookEngine, TheGyroBasedTiltKeepsTheDampingThatTheInclinometerAloneCancels) {
  const EngineModel e = EngineModel::load("");
  const auto rail = test::rail_for(e, 12, 3);
  SimulationOptions so;
  so.duration_s = 12;
  const SensorSet& typical = sensor_set("typical");
  static_cast<SensorDensities&>(so.host.noise) = typical.density;
  so.host.sensors = typical.response;
  PassiveController passive;
  const double a_p = rms_after(simulate_engine(e, &passive, *rail, so), "a_com", 2);
  SkyhookOptions old;
  old.tilt_tau_s = 0;  // a_com + g theta_i: the inclinometer's -a_lat/g cancels the acceleration
  SkyhookController gyro(e.parameters(), 1e-3), inclinometer(e.parameters(), 1e-3, old);
  const double a_gyro = rms_after(simulate_engine(e, &gyro, *rail, so), "a_com", 2);
  const double a_incl = rms_after(simulate_engine(e, &inclinometer, *rail, so), "a_com", 2);
  // the reductions 1 - a / a_p: the inclinometer alone keeps about a seventh of the
  // signal at the body modes (tests/skyhook_test.cc), so of the reduction too
  EXPECT_LT(a_gyro, 0.8 * a_p) << a_gyro << " vs passive " << a_p;
  EXPECT_GT(1 - a_incl / a_p, 0) << a_incl << " vs passive " << a_p;
  EXPECT_LT(1 - a_incl / a_p, 0.5 * (1 - a_gyro / a_p)) << a_incl << ", gyro " << a_gyro << ", passive " << a_p;
}

}  // namespace
}  // namespace elevsim
