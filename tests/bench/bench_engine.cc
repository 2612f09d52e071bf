// Throughput of the simulation building blocks, in steps per second.

#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <Eigen/Dense>

#include "controllers/laws/passive_controller.h"
#include "controllers/model/car_state_space.h"
#include "controllers/model/discretization.h"
#include "plugin/controller_host.h"
#include "plugin/engine_model.h"
#include "plugin/rail_profile.h"

namespace {

using elevsim::EngineModel;

// long enough that no benchmark run reaches the end of the excitation
elevsim::RailContext rail_context(const EngineModel& engine) {
  elevsim::RailContext ctx;
  ctx.duration_s = 1000;
  ctx.h = engine.parameters().h;
  return ctx;
}

void report_steps(benchmark::State& state, const EngineModel* engine = nullptr) {
  state.SetItemsProcessed(state.iterations());
  if (engine)  // simulated seconds per wall second
    state.counters["realtime_x"] =
        benchmark::Counter(static_cast<double>(state.iterations()) * engine->timestep(), benchmark::Counter::kIsRate);
}

// mj_step of the built-in car with no controller bound: rail actuators at 0,
// the control callback returns at once for this unbound mjData.
void BM_BareEngine(benchmark::State& state) {
  auto engine = EngineModel::load("");
  elevsim::DataPtr d = engine.make_data();
  for (auto _ : state) mj_step(engine.model(), d.get());
  benchmark::DoNotOptimize(d->qpos[0]);
  report_steps(state, &engine);
}
BENCHMARK(BM_BareEngine);
// a fixed number of steps, for instruction counts under callgrind (scripts/dev/bench-engine.sh --instructions)
BENCHMARK(BM_BareEngine)->Name("BM_BareEngine/fixed")->Iterations(4000);

// mj_step with a passive controller and the "white" rail hosted in the
// MuJoCo control callback (rail played back at each RK4 stage, 1 kHz ticks).
void BM_EnginePassiveCallback(benchmark::State& state) {
  auto engine = EngineModel::load("");
  elevsim::DataPtr d = engine.make_data();
  const auto ctx = rail_context(engine);
  auto rail = elevsim::make_rail("white", ctx);
  elevsim::PassiveController passive;
  {
    elevsim::ControllerHost host(engine, d.get(), &passive, *rail);
    for (auto _ : state) {
      mj_step(engine.model(), d.get());
      if (d->time >= ctx.duration_s) mj_resetData(engine.model(), d.get());  // host restarts its schedule
    }
    state.counters["ticks"] = static_cast<double>(host.ticks());
  }  // host unbinds d here
  benchmark::DoNotOptimize(d->qpos[0]);
  report_steps(state, &engine);
}
BENCHMARK(BM_EnginePassiveCallback);

// mj_step with the rail played back through the callback and no controller
// bound (rail playback only, no ticks): what a controlled run costs beyond the
// bare engine before any controller, for instruction counts (fixed steps)
void BM_EngineRailOnly(benchmark::State& state) {
  auto engine = EngineModel::load("");
  elevsim::DataPtr d = engine.make_data();
  elevsim::RailContext ctx;
  ctx.duration_s = 30;
  ctx.h = engine.parameters().h;
  auto rail = elevsim::make_rail("white", ctx);
  {
    elevsim::ControllerHost host(engine, d.get(), nullptr, *rail);
    for (auto _ : state) mj_step(engine.model(), d.get());
  }
  benchmark::DoNotOptimize(d->qpos[0]);
  report_steps(state, &engine);
}
BENCHMARK(BM_EngineRailOnly)->Name("BM_EngineRailOnly/fixed")->Iterations(4000);

// One step x <- Ad x + Bd w of the analytic model, discretised by zero-order
// hold at the engine timestep; fixed-size 12x12 matrices, fixed random input.
void BM_AnalyticDiscreteStep(benchmark::State& state) {
  using Mat = Eigen::Matrix<double, elevsim::kStates, elevsim::kStates>;
  using Vec = Eigen::Matrix<double, elevsim::kStates, 1>;
  using Mat12x12 = Eigen::Matrix<double, elevsim::kStates, elevsim::kRailInputs + elevsim::kForceInputs>;
  using In = Eigen::Matrix<double, elevsim::kRailInputs + elevsim::kForceInputs, 1>;

  auto engine = EngineModel::load("");
  auto ss = elevsim::make_state_space(engine.parameters());
  auto z = elevsim::discretize_zoh(ss.A, ss.B(), engine.timestep());
  const Mat Ad = z.Ad;
  const Mat12x12 Bd = z.Bd;
  std::srand(1);
  const In w = In::Random() * 1e-4;  // random but fixed input
  Vec x = Vec::Zero();
  for (auto _ : state) {
    x = Ad * x + Bd * w;
    benchmark::DoNotOptimize(x.data());
    benchmark::ClobberMemory();
  }
  report_steps(state);
}
BENCHMARK(BM_AnalyticDiscreteStep);

// rail->at(t) for the default "white" rail, t advancing by 0.0005 s and
// wrapping at the end of the excitation.
void BM_RailPlayback(benchmark::State& state) {
  auto engine = EngineModel::load("");
  const auto ctx = rail_context(engine);
  auto rail = elevsim::make_rail("white", ctx);
  elevsim::RailSample sample;
  double t = 0;
  for (auto _ : state) {
    rail->at(t, sample);
    benchmark::DoNotOptimize(sample);
    t += 0.0005;
    if (t > ctx.duration_s) t = 0;
  }
  report_steps(state);
}
BENCHMARK(BM_RailPlayback);

}  // namespace

BENCHMARK_MAIN();
