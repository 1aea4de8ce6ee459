# A project that builds hexapod from source as a subproject (add_subdirectory), configured by the
# InstallAndConsume test (tests/consumer/install_and_consume.cmake): hexapod's tests and benchmarks
# must stay off, and the hexapod:: targets must be there, the same names as an installed package's.
cmake_minimum_required(VERSION 3.25)
project(hexapod_subproject LANGUAGES CXX)
add_subdirectory(${HEXAPOD_SOURCE} hexapod)
foreach(layer core analysis solvers design calibration io)
  if(NOT TARGET hexapod::${layer})
    message(FATAL_ERROR "no target hexapod::${layer}")
  endif()
endforeach()
if(HEXAPOD_BUILD_TESTS OR HEXAPOD_BUILD_BENCH OR TARGET hexapod_core_tests)
  message(FATAL_ERROR "hexapod's tests or benchmarks are on in a subproject")
endif()
add_executable(consumer ${CMAKE_CURRENT_LIST_DIR}/../consumer/main.cpp)
target_link_libraries(consumer PRIVATE hexapod::io)
message(STATUS "hexapod as a subproject: targets hexapod::core..io, no tests or benchmarks")
