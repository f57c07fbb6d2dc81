cmake_minimum_required(VERSION 3.25)
project(crowdwalk VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Safe navigation of a biped robot walking in a crowd (Bohorquez et al., Humanoids 2016)")

option(CROWDWALK_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CROWDWALK_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(CROWDWALK_BUILD_PYTHON "Build the Python module crowdwalk (pybind11, /usr/bin/python3; doc/python.md)" ON)
option(CROWDWALK_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(CROWDWALK_NATIVE "Compile for this machine's CPU (-march=native): faster, not portable" OFF)
option(CROWDWALK_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer (scripts/sanitize.sh)" OFF)
option(CROWDWALK_FUZZ "Build the fuzz harnesses as libFuzzer programs (clang only; doc/reliability.md)" OFF)
set(CROWDWALK_FUZZ_SECONDS 10 CACHE STRING "How long ctest fuzzes each harness with CROWDWALK_FUZZ")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# -march=native for every target of the project at once: Eigen objects cross translation units,
# and mixing vector widths between them breaks Eigen's alignment assumptions. Off by default so
# that a build runs on any x86-64; doc/benchmarks.md gives the solver's times both ways.
if(CROWDWALK_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native CROWDWALK_HAS_MARCH_NATIVE)
  if(NOT CROWDWALK_HAS_MARCH_NATIVE)
    message(FATAL_ERROR "CROWDWALK_NATIVE=ON but ${CMAKE_CXX_COMPILER} does not accept -march=native")
  endif()
  add_compile_options(-march=native)
endif()

# Sanitizers for every target at once (a library without them would hide its errors from the
# tests); with CROWDWALK_FUZZ also libFuzzer's coverage instrumentation, for the same reason.
if(CROWDWALK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CROWDWALK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CROWDWALK_FUZZ=ON needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

# Warnings for every target of this project (not exported to consumers).
add_library(crowdwalk_warnings INTERFACE)
target_compile_options(crowdwalk_warnings INTERFACE -Wall -Wextra -Wshadow -Wconversion -Wno-sign-conversion
                       -Wno-restrict  # GCC 12 false positives in std::string concatenation (GCC bug 105329)
                       $<$<BOOL:${CROWDWALK_WARNINGS_AS_ERRORS}>:-Werror>)

# One library target per module; dependencies run one way:
#   core <- lexls <- walking <- strategies <- sim <- eval <- apps;  crowd <- core only.
include(cmake/module.cmake)
add_subdirectory(src/core)
add_subdirectory(src/lexls)
add_subdirectory(src/walking)
add_subdirectory(src/crowd)
add_subdirectory(src/strategies)
add_subdirectory(src/sim)
add_subdirectory(src/eval)
add_subdirectory(apps/crowdwalk)

if(CROWDWALK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(fuzz)
endif()
if(CROWDWALK_BUILD_PYTHON AND (CROWDWALK_SANITIZE OR CROWDWALK_FUZZ))
  # /usr/bin/python3 cannot load a module built with the sanitizers (their runtime must come first).
  message(STATUS "crowdwalk Python module: not built with CROWDWALK_SANITIZE or CROWDWALK_FUZZ")
elseif(CROWDWALK_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(CROWDWALK_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

include(cmake/install.cmake)
