// The GA's training loop (controllers/tuning/training_loop) against the engine: the
// loop closed around the analytic car's design model, with ideal sensors,
// gives each law the cost the engine gives it on the same rail record. This
// is what lets the GA tune on the analytic basis; on the identified basis the
// loop closes around the identified model instead (docs/control.md 5e says
// how far that loop is from the engine).
#include <gtest/gtest.h>

#include <cmath>

#include "cases/case_pipeline.h"
#include "controllers/model/control_design_model.h"
#include "controllers/tuning/training_loop.h"
#include "tests/mujoco_fixture.h"

namespace elevsim {
namespace {

ENGINE_TEST(TrainingLoop, OnTheAnalyticCarWithIdealSensorsItGivesEachLawTheEnginesCost) {
  CaseDescription c;
  c.car.load.load = "light";
  c.control.sensors = "ideal";  // the loop has the noise densities and nothing else of a sensor
  c.rail.seed = 3;
  const EngineModel engine = load_engine(c.car);
  const CarParameters& p = engine.parameters();
  // lqg on the identified basis (the default) and im-smc on the model identified on the engine:
  // neither law is designed on the analytic car the loop closes around
  SharedPreparation shared;
  const double duration_s = 20, warmup_s = 2;
  RailOptions train = c.rail;
  train.seed += kTrainingSeedOffset;
  for (const std::string name : {"passive", "lqg", "im-smc"}) {
    SCOPED_TRACE(name);
    const PreparedController prepared = shared.prepare(name, engine, c.control, c.rail, c.preparation);
    const ControllerSetup& s = prepared.setup;
    const DesignModel car = analytic_design_model(p, s.control_period_s, s.actuator_lag_s);
    const Eigen::MatrixXd R = training_rail(train, engine, duration_s, s.control_period_s);
    const std::unique_ptr<Controller> law = make_controller(name, p, s);
    const double loop = controller_training_cost(car, p.u_max, *law, s.noise, R, c.rail.seed + 101, warmup_s);

    // the engine on the same rail record (the sensor noise's own realisation)
    CaseDescription on_engine = c;
    on_engine.controller = name;
    on_engine.rail = train;
    on_engine.duration_s = duration_s;
    on_engine.warmup_s = warmup_s;
    const CaseResult r = run_prepared_case(engine, engine, on_engine, prepared);
    const double rms = r.indicators["acceleration"]["rms"].get<double>();
    ASSERT_GT(rms, 1e-3);  // m/s^2: the car is excited
    // the loop's cost carries a force-limit penalty; none of these laws reaches the limit
    EXPECT_LT(r.actuator["force"]["max"].get<double>(), p.u_max[0]);
    // 1 %: the loop's ZOH of the rail and its own noise realisation (measured within 0.4 %)
    EXPECT_NEAR(loop, rms, 0.01 * rms);
  }
}

}  // namespace
}  // namespace elevsim
