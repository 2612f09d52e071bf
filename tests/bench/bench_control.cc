// One control step of each controller (observer update and law), and the
// engine stepping with each controller in the callback.

#include <benchmark/benchmark.h>

#include <cmath>

#include "controllers/controller_registry.h"
#include "controllers/laws/im_smc_controller.h"
#include "controllers/laws/lqg_controller.h"
#include "controllers/model/car_state_space.h"
#include "controllers/model/control_design_model.h"
#include "controllers/model/discretization.h"
#include "plugin/controller_host.h"
#include "plugin/engine_model.h"

namespace {

using elevsim::EngineModel;

// the analytic car at 5 ms as an identified model with gap outputs
elevsim::DiscreteStateSpace analytic_model(const elevsim::CarParameters& p) {
  using O = elevsim::Output;
  auto c = elevsim::make_state_space(p, {O::CarDisplacement, O::Tilt, O::CarAcceleration, O::TiltAcceleration, O::Shoe1,
                                         O::Shoe2, O::Shoe3, O::Shoe4});
  for (int i = 0; i < 4; ++i) c.C.row(4 + i) -= c.C.row(0) + p.h[i] * c.C.row(1);
  Eigen::MatrixXd B(12, 8), D(8, 8);
  B << c.B_u, c.B_rail.leftCols(4);
  D << c.D_u, c.D_rail.leftCols(4);
  const auto z = elevsim::discretize_zoh(c.A, B, 0.005);
  return {z.Ad, z.Bd, c.C, D, 0.005};
}

std::unique_ptr<elevsim::Controller> make(const std::string& name, const EngineModel& e) {
  elevsim::ControllerSetup s;
  s.identified = analytic_model(e.parameters());
  s.identified_outputs = {"x_c", "theta", "a_com", "theta_ddot", "gap1", "gap2", "gap3", "gap4"};
  s.identified_reading.block_mean_outputs = false;
  if (name == "im-smc-adaptive") {  // --adapt on: the load estimator and the interpolated law
    s.hand.at<elevsim::ImSmcOptions>().adapt = true;
    s.identified_reading.car_mass_kg = e.parameters().m_c;
    s.identified_reading.car_inertia_kgm2 = e.parameters().I_c;
    s.hand.at<elevsim::ImSmcOptions>().adapt_warmup_s = 0;
    return elevsim::make_controller("im-smc", e.parameters(), s);
  }
  return elevsim::make_controller(name, e.parameters(), s);
}

void BM_ControlStep(benchmark::State& state, const std::string& name) {
  const auto engine = EngineModel::load("");
  auto c = make(name, engine);
  elevsim::Measurement y;
  y.a_com = 0.01;
  y.gap[0] = 1e-5;
  y.rail_map[0] = 1e-4;  // read by im-smc-map alone
  elevsim::Forces u{};
  c->reset();
  for (auto _ : state) {
    y.t += 1e-3;
    y.force[0] = 10 * std::sin(1e3 * y.t);
    c->compute(y, u);
    benchmark::DoNotOptimize(u[0]);
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_ControlStep, lqg, std::string("lqg"));
BENCHMARK_CAPTURE(BM_ControlStep, im_smc, std::string("im-smc"));
BENCHMARK_CAPTURE(BM_ControlStep, im_smc_adaptive, std::string("im-smc-adaptive"));
BENCHMARK_CAPTURE(BM_ControlStep, im_smc_map, std::string("im-smc-map"));
BENCHMARK_CAPTURE(BM_ControlStep, lqr_oracle, std::string("lqr-oracle"));

// building the adaptive law: the nominal design and the 25 load-corrected ones
void BM_ImSmcAdaptiveDesign(benchmark::State& state) {
  const auto engine = EngineModel::load("");
  for (auto _ : state) benchmark::DoNotOptimize(make("im-smc-adaptive", engine).get());
}
BENCHMARK(BM_ImSmcAdaptiveDesign)->Unit(benchmark::kMillisecond);

// engine steps per second with each controller hosted in the callback
void BM_EngineWithController(benchmark::State& state, const std::string& name) {
  const auto engine = EngineModel::load("");
  auto c = make(name, engine);
  elevsim::DataPtr d = engine.make_data();
  elevsim::RailContext ctx;
  ctx.duration_s = 30;
  ctx.h = engine.parameters().h;
  auto rail = elevsim::make_rail("white", ctx);
  {
    elevsim::ControllerHost host(engine, d.get(), c.get(), *rail);
    for (auto _ : state) {
      mj_step(engine.model(), d.get());
      if (d->time >= ctx.duration_s) mj_resetData(engine.model(), d.get());
    }
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_EngineWithController, passive, std::string("passive"));
BENCHMARK_CAPTURE(BM_EngineWithController, lqg, std::string("lqg"));
BENCHMARK_CAPTURE(BM_EngineWithController, im_smc, std::string("im-smc"));
BENCHMARK_CAPTURE(BM_EngineWithController, im_smc_adaptive, std::string("im-smc-adaptive"));
// a fixed number of steps, for instruction counts under callgrind (scripts/dev/bench-engine.sh --instructions)
BENCHMARK_CAPTURE(BM_EngineWithController, passive_fixed, std::string("passive"))->Iterations(4000);
BENCHMARK_CAPTURE(BM_EngineWithController, lqg_fixed, std::string("lqg"))->Iterations(4000);
BENCHMARK_CAPTURE(BM_EngineWithController, im_smc_fixed, std::string("im-smc"))->Iterations(4000);

}  // namespace
