cmake_minimum_required(VERSION 3.25)
project(hexapod VERSION 0.1.0 LANGUAGES CXX)

if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()

# Tests and benchmarks are built by default only when hexapod is the project being built, not
# when it is a subproject of another (add_subdirectory, FetchContent).
option(HEXAPOD_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(HEXAPOD_BUILD_BENCH "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})

# Unity builds: every library, the executable and every test program compiles as one translation
# unit, so the heavy headers (Eigen, Ceres's Jet, yaml-cpp, nlohmann/json, CLI11, gtest) are parsed
# and their templates instantiated and compiled once per target instead of once per file; this
# halves the build's CPU time (docs/performance.md, "Build and CI time"). The files of a target
# therefore never share a file-local name, and every target also builds file by file
# (-DHEXAPOD_UNITY_BUILD=OFF), for quicker rebuilds of one edited file.
option(HEXAPOD_UNITY_BUILD "Compile each target as one translation unit" ON)

# The hardening build of .ci/run: AddressSanitizer and UndefinedBehaviorSanitizer on every target
# of the project (any report aborts), and with clang the libFuzzer targets of tests/fuzz, with
# the code under test instrumented for the fuzzer's coverage.
option(HEXAPOD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HEXAPOD_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
if(HEXAPOD_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "HEXAPOD_BUILD_FUZZERS needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(Ceres REQUIRED)
find_package(NLopt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

include(GNUInstallDirs)
include(cmake/HexapodTarget.cmake)
add_subdirectory(src)

include(cmake/HexapodInstall.cmake)

if(HEXAPOD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HEXAPOD_BUILD_BENCH)
  add_subdirectory(bench)
endif()
