find_package(benchmark REQUIRED)
file(GLOB HEXAPOD_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${HEXAPOD_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE hexapod_io benchmark::benchmark)
endforeach()
# check_bench starts the hexapod executable.
target_compile_definitions(check_bench PRIVATE HEXAPOD_EXE="$<TARGET_FILE:hexapod>")
add_dependencies(check_bench hexapod)
# optimize_bench reads the shipped problem files.
target_compile_definitions(optimize_bench PRIVATE HEXAPOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# calibrate_bench's naive baseline builds its own ceres::Problem.
target_link_libraries(calibrate_bench PRIVATE Ceres::ceres)
