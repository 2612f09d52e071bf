# the elevsim command: one small file per subcommand
add_executable(elevsim
  main.cc
  common_options.cc
  controller_preparation.cc
  progress_bar.cc
  cmd_run.cc
  cmd_crosscheck.cc
  cmd_ride.cc
  cmd_identify.cc
  cmd_compare.cc
  cmd_benchmark.cc benchmark_report.cc benchmark_tables.cc benchmark_figures.cc
  cmd_render.cc
  cmd_sweep.cc
  sweep_spec.cc
  sweep_mpi.cc
)
target_link_libraries(elevsim PRIVATE elevsim_plugin elevsim_render CLI11::CLI11 PkgConfig::TOMLPP)

# MPI for sweeps across machines, when found (Debian: libopenmpi-dev)
if(ELEVSIM_WITH_MPI AND MPI_CXX_FOUND)
  target_compile_definitions(elevsim PRIVATE ELEVSIM_HAVE_MPI=1)
  target_link_libraries(elevsim PRIVATE MPI::MPI_CXX)
endif()
