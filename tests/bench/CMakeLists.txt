# Google Benchmark programs: engine stepping, controller hosting, the analytic
# discrete model and rail playback (steps per second), whole trips and frames.
add_executable(elevsim_bench bench_engine.cc bench_identification.cc bench_control.cc bench_render.cc
  bench_trip.cc)
target_link_libraries(elevsim_bench PRIVATE elevsim_plugin elevsim_render benchmark::benchmark)

