# cli: the hexapod executable, one file per subcommand.
add_executable(
  hexapod
  analyze.cpp
  argument_checks.cpp
  calibrate.cpp
  calibrate_targets.cpp
  calibration_options.cpp
  check.cpp
  design_options.cpp
  fk.cpp
  ik.cpp
  kinematics_options.cpp
  main.cpp
  optimize.cpp
  plan_calibration.cpp
  reproduce.cpp
  run_record.cpp
  simulate_metrology.cpp
  simulation_target_options.cpp)
set(root ${PROJECT_BINARY_DIR}/include/cli)
file(MAKE_DIRECTORY ${root}/hexapod)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${root}/hexapod/cli SYMBOLIC)
target_include_directories(hexapod PRIVATE ${root})
target_link_libraries(hexapod PRIVATE hexapod::io CLI11::CLI11)
hexapod_target_options(hexapod)
# ./build/hexapod, where the README says it is.
set_target_properties(hexapod PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
