cmake_minimum_required(VERSION 3.25)
project(elevsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_compile_options(-Wall -Wextra)

option(ELEVSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ELEVSIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(ELEVSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(ELEVSIM_SANITIZE)
  # every UBSan finding aborts; scripts/test-sanitizers.sh sets the run-time options
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# every dependency is a Debian 12 package (scripts/install-deps.sh installs them)
# MuJoCo 2.2.2 (libmujoco-dev). Its CMake package points at qhull headers that
# libmujoco-dev does not depend on, so the library is found directly.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
add_library(elevsim_mujoco INTERFACE)
target_include_directories(elevsim_mujoco INTERFACE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(elevsim_mujoco INTERFACE ${MUJOCO_LIBRARY})
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
# SLICOT (libslicot-dev): the discrete Riccati equation (SB02OD)
find_library(SLICOT_LIBRARY slicot REQUIRED)
# pagmo2 (libpagmo-dev): the genetic algorithm that tunes the LQR weights
find_package(Pagmo REQUIRED)
# MPI (libopenmpi-dev), optional: sweeps over many machines
option(ELEVSIM_WITH_MPI "Build elevsim sweep with MPI when MPI is found" ON)
if(ELEVSIM_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
# toml++ (libtomlplusplus-dev): sweep files
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

add_subdirectory(common)
add_subdirectory(controllers)
add_subdirectory(analysis)
add_subdirectory(plugin)
add_subdirectory(render)
add_subdirectory(cases)
add_subdirectory(apps)

if(ELEVSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(ELEVSIM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests/bench)
endif()
