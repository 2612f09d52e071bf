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
  cmd_render.cc
  cmd_sweep.cc
  sweep_spec.cc
)
target_link_libraries(elevsim PRIVATE elevsim_plugin elevsim_render CLI11::CLI11 PkgConfig::TOMLPP)
