# the case pipeline: what a run of one controller on one car is (the car, the
# rail, the host, the preparation), the preparation itself (the tuned parts'
# GA tunings, IM-SMC's identification), the identified model's file, and
# prepare -> build -> rail -> simulate -> metrics as one call; identify's study
# (identify_study) and the benchmark's results and perturbed plants
# (benchmark_report, benchmark_rows, benchmark_mismatch, benchmark_population, benchmark_effort) and the
# benchmark as a plan and a run (benchmark_study). No flags, no printing.
add_library(elevsim_cases STATIC
  case_options.cc
  controller_files.cc
  controller_preparation.cc
  identify_study.cc
  benchmark_effort.cc
  benchmark_load_change.cc
  benchmark_mismatch.cc
  benchmark_population.cc
  benchmark_rows.cc
  benchmark_report.cc
  benchmark_runner.cc
  benchmark_study.cc
  case_pipeline.cc
)
target_include_directories(elevsim_cases PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(elevsim_cases PUBLIC elevsim_plugin)
