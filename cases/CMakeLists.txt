# the case pipeline: what a run of one controller on one car is (the car, the
# rail, the host, the preparation), the preparation itself (the tuned parts'
# GA tunings, IM-SMC's identification), the identified model's file, and
# prepare -> build -> rail -> simulate -> metrics as one call; identify's study
# (identify_study) and its records (identify_records); compare's
# (compare_study), trip's (trip_study) and run's
# results (run_study); ride's study of a record (ride_study); the commands'
# figures (run_figures, identify_figures, crosscheck_figures); the control
# options' rows, each field's flag, help, range or names (control_option_rows).
# No flags are parsed here.
#
# benchmark/: the benchmark study as a plan and a run (benchmark_study), its
# runner (the preparations, the perturbed plants, the pool of case threads),
# its results and statistics (benchmark_report, benchmark_rows,
# benchmark_mismatch, benchmark_population, benchmark_effort,
# benchmark_load_change), and what it shows of them: report.md, the terminal's
# table and the figures (benchmark_output.h)
#
# sweep/: a sweep file's grid as cases (sweep_spec), the cases on a pool of
# threads (sweep_runner) and the table of their rows, its journal and resume
# (sweep_results)
add_library(elevsim_cases STATIC
  case_options.cc
  control_option_rows.cc
  controller_files.cc
  controller_preparation.cc
  car_identification.cc
  identify_study.cc
  identify_records.cc
  compare_study.cc
  trip_study.cc
  run_study.cc
  run_figures.cc
  ride_study.cc
  identify_figures.cc
  crosscheck_figures.cc
  compare_figures.cc
  case_pipeline.cc
  benchmark/benchmark_effort.cc
  benchmark/benchmark_load_change.cc
  benchmark/benchmark_mismatch.cc
  benchmark/benchmark_population.cc
  benchmark/benchmark_rows.cc
  benchmark/benchmark_report.cc
  benchmark/benchmark_runner.cc
  benchmark/benchmark_study.cc
  benchmark/benchmark_tables.cc
  benchmark/benchmark_figures.cc
  benchmark/benchmark_effort_output.cc
  benchmark/benchmark_load_change_output.cc
  sweep/sweep_spec.cc
  sweep/sweep_runner.cc
  sweep/sweep_results.cc
  sweep/sweep_figure.cc
)
target_include_directories(elevsim_cases PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(elevsim_cases PUBLIC elevsim_plugin PkgConfig::TOMLPP)
