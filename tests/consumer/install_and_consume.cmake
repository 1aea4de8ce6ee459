# Run by the InstallAndConsume test: installs BUILD_DIR into SCRATCH/prefix, configures and builds
# the consumer project against it with find_package(hexapod), runs it on DESIGN, and checks what
# it prints; then configures tests/subproject, which adds the hexapod sources (HEXAPOD_SOURCE) with
# add_subdirectory and checks the hexapod:: targets and that tests and benchmarks stay off.
file(REMOVE_RECURSE ${SCRATCH})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${SCRATCH}/prefix
                RESULT_VARIABLE status OUTPUT_QUIET)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${status})")
endif()
foreach(installed bin/hexapod include/hexapod/core/kinematics.hpp include/hexapod/io/design_loader.hpp
                  lib/libhexapod_io.a lib/cmake/hexapod/hexapodConfig.cmake)
  if(NOT EXISTS ${SCRATCH}/prefix/${installed})
    message(FATAL_ERROR "not installed: ${installed}")
  endif()
endforeach()
set(flags)
if(SANITIZE)
  set(flags -DCMAKE_CXX_FLAGS=-fsanitize=address,undefined
            -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${SCRATCH}/build
                        -DCMAKE_PREFIX_PATH=${SCRATCH}/prefix -DCMAKE_BUILD_TYPE=Release
                        -DCMAKE_CXX_COMPILER=${CONSUMER_CXX} ${flags}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "configuring the consumer failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${SCRATCH}/build RESULT_VARIABLE status
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "building the consumer failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${SCRATCH}/build/consumer ${DESIGN} RESULT_VARIABLE status
                OUTPUT_VARIABLE out)
if(NOT status EQUAL 0 OR NOT out MATCHES "DECam configuration 2: leg 1 is [0-9.]+ mm long"
   OR NOT out MATCHES "bad.yaml:[0-9]+")
  message(FATAL_ERROR "the consumer failed (${status}): ${out}")
endif()
execute_process(COMMAND ${SCRATCH}/prefix/bin/hexapod --version OUTPUT_VARIABLE version)
if(NOT version MATCHES "^hexapod [0-9]+\\.[0-9]+\\.[0-9]+")
  message(FATAL_ERROR "the installed hexapod --version printed: ${version}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${HEXAPOD_SOURCE}/tests/subproject -B ${SCRATCH}/sub
                        -DHEXAPOD_SOURCE=${HEXAPOD_SOURCE} -DCMAKE_CXX_COMPILER=${CONSUMER_CXX}
                RESULT_VARIABLE status OUTPUT_VARIABLE sub_out ERROR_VARIABLE err)
if(NOT status EQUAL 0 OR NOT sub_out MATCHES "hexapod as a subproject")
  message(FATAL_ERROR "configuring hexapod as a subproject failed:\n${sub_out}\n${err}")
endif()
message(STATUS "installed, found and used: ${out}; configured as a subproject")
file(REMOVE_RECURSE ${SCRATCH})
