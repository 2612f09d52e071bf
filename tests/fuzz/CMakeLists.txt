# Fuzz harnesses of the parsers of user input, one per parser. By default each
# is linked with replay_main.cc, which runs it on its corpus (corpus/NAME) and
# regression inputs (regressions/NAME), and ctest runs that as FuzzName. With
# -DELEVSIM_FUZZ=ON (clang) they are libFuzzer targets, with ASan and UBSan;
# scripts/dev/fuzz.sh runs each for a bounded number of executions.
option(ELEVSIM_FUZZ "Build the fuzz harnesses as libFuzzer targets (clang)" OFF)

set(fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
if(ELEVSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ELEVSIM_FUZZ needs clang: -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # coverage and sanitizers in the parsers' libraries (MuJoCo, the controllers
  # and the third-party parsers stay uninstrumented)
  foreach(lib elevsim_analysis elevsim_plugin elevsim_cases elevsim_app_parsers)
    target_compile_options(${lib} PRIVATE ${fuzz_sanitizers} -fsanitize=fuzzer-no-link)
    target_link_options(${lib} INTERFACE ${fuzz_sanitizers})
  endforeach()
endif()

# MuJoCo is not instrumented and keeps a model in one buffer, where ASan sees
# nothing, yet its large allocations cost ~20x under ASan's allocator: the MJCF
# harness has UBSan alone, on its own copy of the model loader
set(mjcf_lib elevsim_plugin)
set(mjcf_sanitizers ${fuzz_sanitizers})
if(ELEVSIM_FUZZ)
  add_library(fuzz_engine_model STATIC ${PROJECT_SOURCE_DIR}/plugin/engine_model.cc
                                       ${PROJECT_SOURCE_DIR}/plugin/engine_model_checks.cc
                                       ${PROJECT_BINARY_DIR}/plugin/embedded_car_model.cc)
  target_link_libraries(fuzz_engine_model PUBLIC elevsim_controllers elevsim_mujoco)
  set(mjcf_sanitizers -fsanitize=undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_compile_options(fuzz_engine_model PRIVATE ${mjcf_sanitizers} -fsanitize=fuzzer-no-link)
  set(mjcf_lib fuzz_engine_model)
endif()

# fuzz_NAME from NAME_fuzz.cc, tested as TEST
function(elevsim_fuzz_target name test lib)
  set(sanitizers ${fuzz_sanitizers})
  if(name STREQUAL "mjcf")
    set(sanitizers ${mjcf_sanitizers})
  endif()
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  if(ELEVSIM_FUZZ)
    add_executable(fuzz_${name} ${name}_fuzz.cc)
    target_compile_options(fuzz_${name} PRIVATE ${sanitizers} -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE ${sanitizers} -fsanitize=fuzzer)
    set(inputs ${corpus})
    if(EXISTS ${regressions})
      list(APPEND inputs ${regressions})
    endif()
    add_test(NAME ${test} COMMAND fuzz_${name} -runs=0 ${inputs})
  else()
    add_executable(fuzz_${name} ${name}_fuzz.cc replay_main.cc)
    target_compile_definitions(fuzz_${name} PRIVATE FUZZ_CORPUS_DIR="${corpus}"
                                                    FUZZ_REGRESSION_DIR="${regressions}")
    add_test(NAME ${test} COMMAND fuzz_${name})
  endif()
  target_link_libraries(fuzz_${name} PRIVATE ${lib})
  set_tests_properties(${test} PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

elevsim_fuzz_target(rail_csv FuzzRailCsv elevsim_plugin)
elevsim_fuzz_target(data_csv FuzzDataCsv elevsim_analysis)
elevsim_fuzz_target(rail_spec FuzzRailSpec elevsim_plugin)
elevsim_fuzz_target(smc_spec FuzzSmcSpec elevsim_cases)
elevsim_fuzz_target(trip_spec FuzzTripSpec elevsim_plugin)
elevsim_fuzz_target(sweep_toml FuzzSweepToml elevsim_cases)
elevsim_fuzz_target(identified_model FuzzIdentifiedModel elevsim_cases)
elevsim_fuzz_target(lqr_weights FuzzLqrWeights elevsim_cases)
elevsim_fuzz_target(smc_parameters FuzzSmcParameters elevsim_cases)
elevsim_fuzz_target(skyhook_gains FuzzSkyhookGains elevsim_cases)
elevsim_fuzz_target(mjcf FuzzMjcf ${mjcf_lib})
