// The cost of a whole trip: the 400 m trip of the README (10 m/s, 1 m/s^2,
// 1.5 m/s^3, 5 s dwells) simulated on the engine with the passive car, and a
// trip video's frames (the shaft's rails scrolling past, joints marked).

#include <benchmark/benchmark.h>

#include "controllers/laws/passive_controller.h"
#include "plugin/engine_simulation.h"
#include "plugin/shaft_rails.h"
#include "render/car_renderer.h"
#include "render/trip_view.h"

namespace {

elevsim::TripSpec readme_trip() {
  elevsim::TripSpec s;
  s.height_m = 400;
  s.speed_mps = 10;
  s.acceleration_mps2 = 1;
  s.jerk_mps3 = 1.5;
  s.dwell_s = 5;
  return s;
}

// one iteration: the whole 60.67 s record at 1 kHz, sensor noise on, as `elevsim trip` runs it
void BM_Trip400mPassive(benchmark::State& state) {
  const auto engine = elevsim::EngineModel::load("");
  const auto rail = elevsim::make_trip_rail(elevsim::kDefaultShaftRail, readme_trip(), engine.parameters().h, 1);
  elevsim::PassiveController passive;
  elevsim::SimulationOptions o;
  o.duration_s = rail->trip().duration_s();
  for (auto _ : state) benchmark::DoNotOptimize(elevsim::simulate_engine(engine, &passive, *rail, o).rows());
  state.counters["simulated_s"] = o.duration_s;
  state.counters["realtime_x"] =
      benchmark::Counter(o.duration_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Trip400mPassive)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

// a frame of the trip video: the shaft around the car at its height, drawn (no encoder)
void BM_RenderTripFrame(benchmark::State& state) {
  const auto engine = elevsim::EngineModel::load("");
  const auto rail = elevsim::make_trip_rail(elevsim::kDefaultShaftRail, readme_trip(), engine.parameters().h, 1);
  elevsim::CarRenderer r(engine, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  long i = 0;
  for (auto _ : state) {
    elevsim::CarView v;
    elevsim::show_shaft(rail->rails(), 0.33 * static_cast<double>(i++ % 1000), elevsim::ShaftWindow{}, v);
    v.title = "bench";
    v.lines_left = "height in the shaft\nspeed";
    v.lines_right = "0 m\n0 m/s";
    benchmark::DoNotOptimize(r.render({v}, 200.0).rgb.data());
  }
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderTripFrame)->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
