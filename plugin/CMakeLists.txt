# the only engine glue: MJCF loading and validation, parameters read back from
# the compiled mjModel, rail playback, controller hosting on mjcb_control,
# headless simulation and linearisation. Rail generators are MuJoCo-free.

# the default car model is compiled into the program so it runs from anywhere
file(READ ${PROJECT_SOURCE_DIR}/models/car.xml ELEVSIM_CAR_XML)
configure_file(embedded_car_model.cc.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_car_model.cc @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/models/car.xml)

add_library(elevsim_plugin STATIC
  rail_profile.cc
  rail_sources.cc
  rail_generators.cc
  rail_csv.cc
  rail_spec.cc
  shaft_rails.cc
  trip_profile.cc
  learned_rail_map.cc
  engine_model.cc
  engine_model_checks.cc
  plant_perturbation.cc
  tick_sensors.cc
  controller_host.cc
  engine_simulation.cc
  simulation_error.cc
  engine_linearization.cc
  crosscheck.cc
  identification_experiment.cc
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_car_model.cc
)
target_include_directories(elevsim_plugin PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(elevsim_plugin PUBLIC elevsim_controllers elevsim_analysis elevsim_mujoco PkgConfig::FFTW3)
