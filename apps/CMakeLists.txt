# the parsers of user input the commands share (flags), a library
# so that tests/fuzz links them too
add_library(elevsim_app_parsers STATIC
  common_options.cc
  flag_checks.cc
  flag_names.cc
  progress_bar.cc
  table_output.cc
)
target_link_libraries(elevsim_app_parsers PUBLIC elevsim_cases CLI11::CLI11)

# the elevsim command: one small file per subcommand
add_executable(elevsim
  main.cc
  cmd_run.cc
  cmd_crosscheck.cc
  cmd_ride.cc
  cmd_identify.cc
  cmd_compare.cc
  cmd_benchmark.cc
  cmd_render.cc
  cmd_sweep.cc
  sweep_mpi.cc
  cmd_trip.cc
)
target_link_libraries(elevsim PRIVATE elevsim_app_parsers elevsim_render)

# elevsim --version: the project's version and the commit of the sources, at every build
add_custom_target(elevsim_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/version.h
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/version.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/version.h)
add_dependencies(elevsim elevsim_version)
target_include_directories(elevsim PRIVATE ${CMAKE_CURRENT_BINARY_DIR})

# MPI for sweeps across machines, when found (Debian: libopenmpi-dev)
if(ELEVSIM_WITH_MPI AND MPI_CXX_FOUND)
  target_compile_definitions(elevsim PRIVATE ELEVSIM_HAVE_MPI=1)
  target_link_libraries(elevsim PRIVATE MPI::MPI_CXX)
endif()
