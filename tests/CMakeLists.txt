find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per layer; each test is registered with CTest on its own.
function(hexapod_add_test_dir dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(target hexapod_${dir}_tests)
  add_executable(${target} ${sources})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest_main)
  # Test code needs no -O3 (the libraries it tests keep the build type's flags): build time.
  target_compile_options(${target} PRIVATE -O1)
  target_compile_definitions(
    ${target} PRIVATE HEXAPOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                      HEXAPOD_EXE="$<TARGET_FILE:hexapod>")
  gtest_discover_tests(${target} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

# ceres/jet.h only (header-only autodiff scalar): the core must compile and differentiate with it.
# The core tests link hexapod_analysis only for the note's designs (analysis/note_values.cpp).
add_library(hexapod_test_jet INTERFACE)
target_include_directories(hexapod_test_jet INTERFACE ${CERES_INCLUDE_DIRS})
target_link_libraries(hexapod_test_jet INTERFACE Ceres::ceres)

hexapod_add_test_dir(core hexapod_analysis hexapod_test_jet)
hexapod_add_test_dir(analysis hexapod_analysis)
hexapod_add_test_dir(design hexapod_io hexapod_test_jet)
hexapod_add_test_dir(solvers hexapod_solvers hexapod_design)
hexapod_add_test_dir(io hexapod_io)
hexapod_add_test_dir(cli hexapod_io)
if(TARGET hexapod_cli_tests)
  add_dependencies(hexapod_cli_tests hexapod)
endif()

# cmake --install into a scratch prefix, then build and run tests/consumer against it, with this
# build's compiler (and, in the sanitized build, its sanitizers: the installed library needs
# their runtimes).
add_test(NAME InstallAndConsume
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DDESIGN=${PROJECT_SOURCE_DIR}/configs/decam-configuration-2.yaml
                 -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/install_and_consume
                 -DCONSUMER_CXX=${CMAKE_CXX_COMPILER} -DSANITIZE=${HEXAPOD_SANITIZE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/install_and_consume.cmake)

# libFuzzer targets (HEXAPOD_BUILD_FUZZERS, clang): one per loader, run by .ci/fuzz.
if(HEXAPOD_BUILD_FUZZERS)
  file(GLOB fuzzers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/*_fuzz.cpp)
  foreach(source ${fuzzers})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
    target_link_libraries(${name} PRIVATE hexapod_io)
    target_compile_definitions(${name} PRIVATE HEXAPOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
