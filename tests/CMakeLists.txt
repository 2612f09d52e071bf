include(GoogleTest)

# controllers/ alone: the analytic model, discretisation, estimators, control
# laws. Linked with elevsim_controllers only, so the linker checks that
# controllers/ never needs the engine.
add_executable(elevsim_controller_tests
  car_dynamics_test.cc
  discretization_test.cc
  modal_analysis_test.cc
  rls_test.cc
  riccati_test.cc
  integrator_stability_test.cc
  im_smc_parameters_test.cc
  skyhook_test.cc
  control_test.cc
  hinf_test.cc
  sensor_set_test.cc
  sensor_observer_test.cc
  sensor_outputs_test.cc
  model_resampling_test.cc
  ga_smc_test.cc
  ga_skyhook_test.cc
  design_basis_test.cc
  design_basis_registry_test.cc
  actuator_model_completion_test.cc
  datasheet_fit_test.cc
  lifted_realisation_test.cc
  realisation_coordinates_test.cc
  transmission_zeros_test.cc
)
target_link_libraries(elevsim_controller_tests PRIVATE elevsim_controllers GTest::gtest_main)
gtest_discover_tests(elevsim_controller_tests DISCOVERY_TIMEOUT 60)

# MuJoCo-free tests of analysis/ and of the rail generators (plugin/'s
# engine-free part), and the identification on generated rails
add_executable(elevsim_unit_tests
  indicators_test.cc
  rail_profile_test.cc
  shaft_rails_test.cc
  trip_profile_test.cc
  trip_report_test.cc
  csv_table_test.cc
  mat_file_test.cc
  atomic_output_test.cc
  seed_statistics_test.cc
  bootstrap_test.cc
  ride_quality_test.cc
  identification_test.cc
)
target_link_libraries(elevsim_unit_tests PRIVATE elevsim_plugin GTest::gtest_main)
gtest_discover_tests(elevsim_unit_tests DISCOVERY_TIMEOUT 60)

# engine tests: MuJoCo model against the analytic model, callback routing, CLI
add_executable(elevsim_engine_tests
  engine_model_test.cc
  divergence_test.cc
  skyhook_engine_test.cc
  crosscheck_test.cc
  controller_host_test.cc
  sensor_set_host_test.cc
  adaptation_test.cc
  rail_map_test.cc
  online_identification_test.cc
  cli_test.cc
  benchmark_cli_test.cc
  mat_output_test.cc
  benchmark_mismatch_test.cc
  benchmark_population_test.cc
  benchmark_effort_test.cc
  benchmark_load_change_test.cc
  design_loop_test.cc
  sweep_resume_test.cc
  identify_time_base_test.cc
  ga_smc_cli_test.cc
  ga_skyhook_cli_test.cc
  training_loop_engine_test.cc
  identification_experiment_test.cc
  design_basis_preparation_test.cc
  design_basis_cli_test.cc
  render_test.cc
  mujoco_fixture_test.cc
  case_pipeline_test.cc
  trip_engine_test.cc
  trip_pipeline_test.cc
  trip_rail_map_test.cc
  trip_render_test.cc
  options_validate_test.cc
)
target_compile_definitions(elevsim_engine_tests PRIVATE
  ELEVSIM_BIN="$<TARGET_FILE:elevsim>" ELEVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(elevsim_engine_tests elevsim)
# elevsim_app_parsers: the field-to-flag table (apps/flag_names) the user's messages go through
target_link_libraries(elevsim_engine_tests PRIVATE elevsim_cases elevsim_render elevsim_app_parsers GTest::gtest_main)
gtest_discover_tests(elevsim_engine_tests DISCOVERY_TIMEOUT 60)
add_subdirectory(fuzz)

# bad input to every subcommand and file format: exit 2, the culprit named,
# nothing written (tests/probe/bad_inputs.sh)
# every figure the docs show is made by a run of scripts/dev/readme-figures.sh
# (tests/probe/docs_figures.sh)
add_test(NAME DocsFigures.Probe COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/probe/docs_figures.sh" "${PROJECT_SOURCE_DIR}")

add_test(NAME BadInputs.Probe
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/probe/bad_inputs.sh" "$<TARGET_FILE:elevsim>" "${PROJECT_SOURCE_DIR}")
