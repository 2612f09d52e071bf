# the case pipeline: what a run of one controller on one car is (the car, the
# rail, the host, the preparation), the preparation itself (GA-LQR tuning,
# IM-SMC identification), the model and weight files, and prepare -> build ->
# rail -> simulate -> metrics as one call. No flags, no printing.
add_library(elevsim_cases STATIC
  case_options.cc
  controller_files.cc
  controller_preparation.cc
  case_pipeline.cc
)
target_include_directories(elevsim_cases PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(elevsim_cases PUBLIC elevsim_plugin)
