# pure C++/Eigen: the analytic car model, identification, estimators, the
# control laws and their tuning, and the controller registry. Never includes a
# MuJoCo header (elevsim_controller_tests links this library alone to check it).
add_library(elevsim_controllers STATIC
  # the entrance: the registry of controllers, and the JSON files they read
  controller_registry.cc
  json_file.cc
  # kinds/: each controller kind describing itself (name, help, properties,
  # tuned part, effort knob, colour, factory), one function a kind
  kinds/passive_kind.cc
  kinds/skyhook_kinds.cc
  kinds/lqr_kinds.cc
  kinds/hinf_kind.cc
  kinds/im_smc_kinds.cc
  kinds/excitation_kinds.cc
  # model/: the analytic car, its state space, discretisation, modes, and the
  # models the laws are designed on
  model/car_parameters.cc
  model/car_dynamics.cc
  model/car_state_space.cc
  model/discretization.cc
  model/modal_analysis.cc
  model/integrator_stability.cc
  model/linear_simulator.cc
  model/transmission_zeros.cc
  model/control_design_model.cc
  model/design_basis.cc
  # identification/: Hankel-Toeplitz least squares, subspace realisation,
  # resampling, completion for IM-SMC, online identification, excitations
  identification/hankel_toeplitz_model.cc
  identification/lifted_identification.cc
  identification/sensor_outputs.cc
  identification/lifted_realisation.cc
  identification/realisation_coordinates.cc
  identification/model_resampling.cc
  identification/actuator_model_completion.cc
  identification/datasheet_fit.cc
  identification/recursive_least_squares.cc
  identification/lifted_regressor.cc
  identification/online_identifier.cc
  identification/excitation_controller.cc
  # estimators/: the car body's state, its load, the rail map
  estimators/car_body_estimator.cc
  estimators/load_correction.cc
  estimators/lifted_load_estimator.cc
  estimators/rail_map_estimator.cc
  estimators/sensor_observer.cc
  # laws/: the control laws
  laws/passive_controller.cc
  laws/skyhook_controller.cc
  laws/skyhook_gains.cc
  laws/riccati.cc
  laws/lqg_controller.cc
  laws/hinf_synthesis.cc
  laws/hinf_controller.cc
  laws/im_smc_controller.cc
  laws/im_smc_parameters.cc
  laws/im_smc_adaptive.cc
  # tuning/: the genetic algorithm, its training loop and the tuned parts
  tuning/ga_search.cc
  tuning/training_loop.cc
  tuning/ga_lqr_tuning.cc
  tuning/ga_smc_tuning.cc
  tuning/ga_skyhook_tuning.cc
)
target_include_directories(elevsim_controllers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(elevsim_controllers PUBLIC elevsim_common Eigen3::Eigen ${SLICOT_LIBRARY} Pagmo::pagmo nlohmann_json::nlohmann_json)
