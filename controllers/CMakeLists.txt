# pure C++/Eigen: the analytic car model, its discretisation and the control laws.
# Never includes a MuJoCo header.
add_library(elevsim_controllers STATIC
  car_parameters.cc
  car_dynamics.cc
  car_state_space.cc
  discretization.cc
  modal_analysis.cc
  integrator_stability.cc
  linear_simulator.cc
  passive_controller.cc
  skyhook_controller.cc
  skyhook_gains.cc
  controller_registry.cc
  hankel_toeplitz_model.cc
  lifted_identification.cc
  excitation_controller.cc
  recursive_least_squares.cc
  control_design_model.cc
  design_basis.cc
  lqg_controller.cc
  model_resampling.cc
  car_body_estimator.cc
  load_correction.cc
  actuator_model_completion.cc
  lifted_realisation.cc
  im_smc_controller.cc
  im_smc_parameters.cc
  online_identifier.cc
  ga_search.cc
  ga_lqr_tuning.cc
  training_loop.cc
  realisation_coordinates.cc
  transmission_zeros.cc
  ga_smc_tuning.cc
  ga_skyhook_tuning.cc
  riccati.cc
  trip_profile.cc
  rail_map_estimator.cc
  json_file.cc
)
target_include_directories(elevsim_controllers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(elevsim_controllers PUBLIC elevsim_common Eigen3::Eigen ${SLICOT_LIBRARY} Pagmo::pagmo nlohmann_json::nlohmann_json)
