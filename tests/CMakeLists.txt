include(GoogleTest)

# MuJoCo-free tests: the analytic model, discretisation, analysis, rails
add_executable(elevsim_unit_tests
  car_dynamics_test.cc
  discretization_test.cc
  modal_analysis_test.cc
  indicators_test.cc
  rail_profile_test.cc
  csv_table_test.cc
  seed_statistics_test.cc
  ride_quality_test.cc
  identification_test.cc
  rls_test.cc
  riccati_test.cc
  control_test.cc
)
target_link_libraries(elevsim_unit_tests PRIVATE elevsim_plugin GTest::gtest_main)
gtest_discover_tests(elevsim_unit_tests DISCOVERY_TIMEOUT 60)

# engine tests: MuJoCo model against the analytic model, callback routing, CLI
add_executable(elevsim_engine_tests
  engine_model_test.cc
  crosscheck_test.cc
  controller_host_test.cc
  adaptation_test.cc
  rail_map_test.cc
  online_identification_test.cc
  cli_test.cc
  sweep_resume_test.cc
  render_test.cc
  mujoco_fixture_test.cc
)
target_compile_definitions(elevsim_engine_tests PRIVATE
  ELEVSIM_BIN="$<TARGET_FILE:elevsim>" ELEVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(elevsim_engine_tests elevsim)
target_link_libraries(elevsim_engine_tests PRIVATE elevsim_plugin elevsim_render GTest::gtest_main)
gtest_discover_tests(elevsim_engine_tests DISCOVERY_TIMEOUT 60)
