cmake_minimum_required(VERSION 3.25)
project(bevsim VERSION 0.1.0 LANGUAGES CXX)

# bevsim: a closed-loop driving simulator with an embedded learned agent.
# Modules and their one-way dependencies (see docs/DESIGN.md):
#   planner <- sim <- agent <- tools

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BEVSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BEVSIM_BUILD_TESTS "Build the GoogleTest suite and the benchmarks" ON)
option(BEVSIM_WITH_TORCH "Build the GPT agent (libtorch); OFF only for quick work on other modules" ON)
option(BEVSIM_WITH_MPI "Let `bevsim regress` split a suite across MPI ranks" OFF)
option(BEVSIM_BUILD_FUZZ "Build the libFuzzer targets of tests/fuzz (clang, with BEVSIM_SANITIZE)" OFF)

# ---- dependencies, each found the way its package exports it ----
list(APPEND CMAKE_PREFIX_PATH /usr/share/sumo/cmake)
find_package(SUMO REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(box2d REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
if(BEVSIM_WITH_TORCH)
  find_package(Torch REQUIRED)
endif()
find_package(Threads REQUIRED)
if(BEVSIM_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

# Warnings are errors on the project's own code only; floating point is not contracted into FMAs,
# so that results are bit-identical across builds.
add_library(bevsim_options INTERFACE)
target_compile_options(bevsim_options INTERFACE -Wall -Wextra -Werror -ffp-contract=off)
target_include_directories(bevsim_options INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bevsim_options INTERFACE
  BEVSIM_VERSION="${PROJECT_VERSION}"
  BEVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(BEVSIM_SANITIZE)
  target_compile_options(bevsim_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(bevsim_options INTERFACE -fsanitize=address,undefined)
  target_compile_definitions(bevsim_options INTERFACE BEVSIM_SANITIZED)
endif()
# libFuzzer's coverage instrumentation on the project's code; the fuzz executables link libFuzzer
# itself (tests/fuzz/CMakeLists.txt). The sanitizer runtime provides the instrumentation's hooks
# in every other executable, so the unit tests of the same build run as usual.
if(BEVSIM_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang" OR NOT BEVSIM_SANITIZE OR NOT BEVSIM_BUILD_TESTS)
    message(FATAL_ERROR "BEVSIM_BUILD_FUZZ needs clang (CXX=clang++), BEVSIM_SANITIZE=ON and BEVSIM_BUILD_TESTS=ON")
  endif()
  target_compile_options(bevsim_options INTERFACE -fsanitize=fuzzer-no-link)
endif()

add_subdirectory(planner)
add_subdirectory(sim)
add_subdirectory(agent)
add_subdirectory(tools)

if(BEVSIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
