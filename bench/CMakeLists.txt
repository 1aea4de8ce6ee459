find_package(benchmark REQUIRED)
# One program per file, each with its naive baseline beside it (docs/performance.md).
foreach(name analysis_bench calibrate_bench check_bench elastic_bench fk_sweep_bench
             kinematics_bench optimize_bench)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE hexapod::io benchmark::benchmark)
  hexapod_target_options(${name})
endforeach()
# check_bench starts the hexapod executable.
target_compile_definitions(check_bench PRIVATE HEXAPOD_EXE="$<TARGET_FILE:hexapod>")
add_dependencies(check_bench hexapod)
# optimize_bench reads the shipped problem files.
target_compile_definitions(optimize_bench PRIVATE HEXAPOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# calibrate_bench's naive baseline builds its own ceres::Problem.
target_link_libraries(calibrate_bench PRIVATE Ceres::ceres)
