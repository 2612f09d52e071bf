// Rendering: frames per second of the off-screen renderer (OSMesa) and of the
// renderer plus the H.264 encoder, at 640x480.

#include <benchmark/benchmark.h>

#include <filesystem>

#include "plugin/engine_model.h"
#include "render/car_renderer.h"
#include "render/video_writer.h"

namespace {

elevsim::CarView moving_view(long i) {
  elevsim::CarView v;
  v.x_c = 3e-4 * std::sin(0.1 * i);
  v.theta = 2e-4 * std::cos(0.13 * i);
  v.force = {100, -80, 60, -40};
  for (auto& r : v.rail) r.assign(60, 1e-4 * std::sin(0.2 * i));
  v.title = "bench";
  v.lines_left = "time";
  v.lines_right = "0 s";
  return v;
}

void BM_RenderFrame(benchmark::State& state) {
  const auto engine = elevsim::EngineModel::load("");
  elevsim::CarRenderer r(engine, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  long i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(r.render({moving_view(i++)}, 200.0).rgb.data());
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderFrame)->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderAndEncode(benchmark::State& state) {
  const auto engine = elevsim::EngineModel::load("");
  elevsim::CarRenderer r(engine, 640, 480);
  const auto file = std::filesystem::temp_directory_path() / "elevsim_bench.mp4";
  elevsim::VideoWriter v(file, 640, 480, 30);
  long i = 0;
  for (auto _ : state) v.add(r.render({moving_view(i++)}, 200.0));
  v.finish();
  std::filesystem::remove(file);
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderAndEncode)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
