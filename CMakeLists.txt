cmake_minimum_required(VERSION 3.25)
project(hexapod VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HEXAPOD_BUILD_TESTS "Build the test suite" ON)
option(HEXAPOD_BUILD_BENCH "Build the Google Benchmark programs" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

add_compile_options(-Wall -Wextra)

# Unity builds: every library, the executable and every test program compiles as one translation
# unit, so the heavy headers (Eigen, Ceres's Jet, yaml-cpp, nlohmann/json, CLI11, gtest) are parsed
# and their templates instantiated and compiled once per target instead of once per file (CLI11,
# header-only, was compiled again in each of the 12 files of the CLI). This halves the build's CPU
# time (docs/performance.md, "Build and CI time"). So the files of a target must not share a
# file-local name (each test file keeps its helpers in a namespace named after the file); they
# still build one by one with -DHEXAPOD_UNITY_BUILD=OFF, for a quicker rebuild of one edited file.
option(HEXAPOD_UNITY_BUILD "Compile each target as one translation unit" ON)
set(CMAKE_UNITY_BUILD ${HEXAPOD_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 0)

# The hardening build of .ci/run (issue 7): AddressSanitizer and UndefinedBehaviorSanitizer on
# everything (any report aborts), and with clang the libFuzzer targets of tests/fuzz, with the
# code under test instrumented for the fuzzer's coverage.
option(HEXAPOD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HEXAPOD_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
if(HEXAPOD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HEXAPOD_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HEXAPOD_BUILD_FUZZERS needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# src/core: Eigen only, header-only templates on the scalar type.
add_library(hexapod_core INTERFACE)
target_include_directories(hexapod_core INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
                                                  $<INSTALL_INTERFACE:include/hexapod>)
target_link_libraries(hexapod_core INTERFACE Eigen3::Eigen)

# src/analysis: named metrics with units, built on the core.
file(GLOB HEXAPOD_ANALYSIS_SOURCES CONFIGURE_DEPENDS src/analysis/*.cpp)
add_library(hexapod_analysis STATIC ${HEXAPOD_ANALYSIS_SOURCES})
target_link_libraries(hexapod_analysis PUBLIC hexapod_core)

# src/design: the design vector, the problem statement and the optimizer's terms. The terms are
# templates on the scalar, instantiated with ceres::Jet (the header-only autodiff scalar, not the
# solver) in as few translation units as possible.
find_package(Ceres REQUIRED)
file(GLOB HEXAPOD_DESIGN_SOURCES CONFIGURE_DEPENDS src/design/*.cpp)
add_library(hexapod_design STATIC ${HEXAPOD_DESIGN_SOURCES})
target_link_libraries(hexapod_design PUBLIC hexapod_analysis hexapod_solvers)
target_include_directories(hexapod_design PRIVATE ${CERES_INCLUDE_DIRS})

# src/solvers: the NLopt and Ipopt back ends and the Ceres calibration, the only place that includes
# their solver headers.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(NLopt REQUIRED)
file(GLOB HEXAPOD_SOLVERS_SOURCES CONFIGURE_DEPENDS src/solvers/*.cpp)
add_library(hexapod_solvers STATIC ${HEXAPOD_SOLVERS_SOURCES})
target_link_libraries(hexapod_solvers PUBLIC hexapod_core PRIVATE PkgConfig::IPOPT NLopt::nlopt
                                                             Ceres::ceres)
find_package(Threads REQUIRED)
target_link_libraries(hexapod_solvers PUBLIC Threads::Threads)

# src/io: YAML designs, JSON/CSV/Markdown output. The built-in default design and requirement set
# are the shipped files, compiled in so that the binary and configs/ cannot disagree.
set(HEXAPOD_DEFAULT_CONFIG ${CMAKE_CURRENT_SOURCE_DIR}/configs/decam-configuration-2.yaml)
set(HEXAPOD_DEFAULT_REQUIREMENTS ${CMAKE_CURRENT_SOURCE_DIR}/configs/requirements/decam-rfi.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${HEXAPOD_DEFAULT_CONFIG}
                                                             ${HEXAPOD_DEFAULT_REQUIREMENTS})
file(READ ${HEXAPOD_DEFAULT_CONFIG} HEXAPOD_DEFAULT_CONFIG_TEXT)
file(READ ${HEXAPOD_DEFAULT_REQUIREMENTS} HEXAPOD_DEFAULT_REQUIREMENTS_TEXT)
configure_file(src/io/builtin_inputs.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_inputs.cpp
               @ONLY)
file(GLOB HEXAPOD_IO_SOURCES CONFIGURE_DEPENDS src/io/*.cpp)
add_library(hexapod_io STATIC ${HEXAPOD_IO_SOURCES}
                              ${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_inputs.cpp)
target_link_libraries(hexapod_io PUBLIC hexapod_analysis hexapod_design hexapod_solvers yaml-cpp
                                        nlohmann_json::nlohmann_json)
target_compile_definitions(hexapod_io PUBLIC HEXAPOD_VERSION="${PROJECT_VERSION}")

# src/cli: the hexapod executable, one file per subcommand.
file(GLOB HEXAPOD_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(hexapod ${HEXAPOD_CLI_SOURCES})
target_link_libraries(hexapod PRIVATE hexapod_io hexapod_design hexapod_solvers CLI11::CLI11)

# cmake --install: the executable, and every library with its headers and a package config, so
# that find_package(hexapod) gives hexapod::core (header-only), hexapod::analysis,
# hexapod::design, hexapod::solvers and hexapod::io downstream (tests/consumer is such a
# project; the config finds the libraries they link).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS hexapod RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(layer core analysis design solvers io)
  set_target_properties(hexapod_${layer} PROPERTIES EXPORT_NAME ${layer})
endforeach()
install(TARGETS hexapod_core hexapod_analysis hexapod_design hexapod_solvers hexapod_io
        EXPORT hexapodTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY src/core src/analysis src/design src/solvers src/io
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hexapod FILES_MATCHING PATTERN "*.hpp")
install(EXPORT hexapodTargets NAMESPACE hexapod::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexapod)
configure_package_config_file(cmake/hexapodConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/hexapodConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexapod)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hexapodConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hexapodConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/hexapodConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexapod)

if(HEXAPOD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HEXAPOD_BUILD_BENCH)
  add_subdirectory(bench)
endif()
