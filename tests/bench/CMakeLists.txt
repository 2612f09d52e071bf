# Google Benchmark programs: engine stepping, controller hosting, the analytic
# discrete model and rail playback (steps per second), whole trips and frames.
add_executable(elevsim_bench bench_engine.cc bench_identification.cc bench_control.cc bench_render.cc
  bench_trip.cc)
target_link_libraries(elevsim_bench PRIVATE elevsim_plugin elevsim_render benchmark::benchmark)

# how far the GA's training loop is from the engine, per law and design basis
# (docs/control.md 5e)
add_executable(elevsim_training_loop_study training_loop_study.cc)
target_link_libraries(elevsim_training_loop_study PRIVATE elevsim_cases)
