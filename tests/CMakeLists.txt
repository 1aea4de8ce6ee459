find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per layer, hexapod_<layer>_tests, of the files given; each test is registered
# with CTest on its own. Helpers shared between files are in support/ ("support/name.hpp").
#   hexapod_add_tests(<layer> SOURCES files... LINK targets...)
function(hexapod_add_tests layer)
  cmake_parse_arguments(arg "" "" "SOURCES;LINK" ${ARGN})
  set(target hexapod_${layer}_tests)
  list(TRANSFORM arg_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/)
  add_executable(${target} ${arg_SOURCES})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE ${arg_LINK} GTest::gtest_main)
  hexapod_target_options(${target})
  # Test code needs no -O3 (the libraries it tests keep the build type's flags): build time.
  target_compile_options(${target} PRIVATE -O1)
  target_compile_definitions(
    ${target} PRIVATE HEXAPOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                      HEXAPOD_EXE="$<TARGET_FILE:hexapod>")
  gtest_discover_tests(${target} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

# The core tests instantiate the core with ceres::Jet (header-only) and use the note's designs
# (analysis/note_values).
hexapod_add_tests(
  core
  SOURCES compliance_test.cpp
          condition_test.cpp
          deflection_test.cpp
          deflection_worst_test.cpp
          forward_kinematics_test.cpp
          geometry_test.cpp
          joint_angles_test.cpp
          kinematics_test.cpp
          load_worst_test.cpp
          modal_test.cpp
          pencil_eigenvalues_test.cpp
          pose_kinematics_test.cpp
          properties_test.cpp
          resolution_test.cpp
          rigid_fit_test.cpp
          rotation_test.cpp
          scalar_value_test.cpp
          segment_distance_test.cpp
          sobol_test.cpp
          statics_test.cpp
  LINK hexapod::analysis Ceres::ceres)
hexapod_add_tests(
  analysis
  SOURCES analysis_test.cpp
          check_test.cpp
          design_analysis_test.cpp
          elastic_test.cpp
          note_tables_test.cpp
          placement_limits_test.cpp
          range_of_motion_test.cpp
          reference_pose_test.cpp
          ring_loads_test.cpp
          step_rounding_statistics_test.cpp
          whole_steps_test.cpp
  LINK hexapod::analysis)
hexapod_add_tests(
  solvers
  SOURCES evaluation_cache_test.cpp ipopt_backend_test.cpp nlopt_backend_test.cpp solve_test.cpp
  LINK hexapod::solvers)
# The design tests read the shipped problem files (io).
hexapod_add_tests(
  design
  SOURCES design_nlp_test.cpp
          design_terms_jet_test.cpp
          joint_parametrization_test.cpp
          optimization_test.cpp
          parametrization_test.cpp
          problem_spec_test.cpp
          term_families_test.cpp
  LINK hexapod::io Ceres::ceres)
hexapod_add_tests(
  calibration
  SOURCES calibration_run_test.cpp
          candidate_poses_test.cpp
          fit_test.cpp
          frame_gauge_test.cpp
          measurement_test.cpp
          null_direction_test.cpp
          plan_run_test.cpp
          plan_test.cpp
          plausibility_test.cpp
          schur_covariance_test.cpp
          simulated_metrology_test.cpp
          target_bundle_test.cpp
          target_residuals_test.cpp
          target_run_test.cpp
          target_start_test.cpp
          truth_comparison_test.cpp
  LINK hexapod::calibration)
hexapod_add_tests(
  io
  SOURCES analysis_markdown_test.cpp
          analysis_page_browser_test.cpp
          analysis_report_test.cpp
          analysis_results_test.cpp
          builtin_inputs_test.cpp
          calibration_report_test.cpp
          calibration_results_test.cpp
          check_figures_test.cpp
          check_report_test.cpp
          check_results_test.cpp
          check_row_text_test.cpp
          csv_reader_test.cpp
          design_elastic_loader_test.cpp
          design_loader_test.cpp
          design_writer_test.cpp
          display_columns_test.cpp
          display_units_test.cpp
          elastic_figures_test.cpp
          elastic_report_test.cpp
          file_kinds_test.cpp
          force_figures_test.cpp
          format_test.cpp
          frame_text_test.cpp
          html_browser_test.cpp
          html_report_test.cpp
          input_file_test.cpp
          kinematics_report_test.cpp
          layout_figures_test.cpp
          markdown_width_test.cpp
          metrology_csv_test.cpp
          null_direction_text_test.cpp
          optimize_report_test.cpp
          optimize_results_test.cpp
          orientation_conventions_test.cpp
          plan_report_test.cpp
          plan_results_test.cpp
          plot_test.cpp
          problem_loader_test.cpp
          quantity_test.cpp
          quoted_test.cpp
          reading_units_test.cpp
          reproduction_doc_test.cpp
          reproduction_results_test.cpp
          requirements_loader_test.cpp
          ring_loads_report_test.cpp
          run_provenance_test.cpp
          sha256_test.cpp
          simulation_results_test.cpp
          target_csv_test.cpp
          target_report_test.cpp
          target_survey_test.cpp
          text_wrap_test.cpp
          variations_test.cpp
          yaml_aliases_test.cpp
          yaml_document_test.cpp
  LINK hexapod::io)
hexapod_add_tests(
  cli
  SOURCES analyze_cli_test.cpp
          bad_input_cli_test.cpp
          bad_input_files_cli_test.cpp
          bad_inputs_corpus_test.cpp
          calibrate_cli_test.cpp
          calibrate_frames_cli_test.cpp
          calibrate_targets_cli_test.cpp
          calibration_options_cli_test.cpp
          check_cli_test.cpp
          commands_cli_test.cpp
          design_options_cli_test.cpp
          determinism_cli_test.cpp
          docs_examples_test.cpp
          elastic_cli_test.cpp
          kinematics_cli_test.cpp
          main_cli_test.cpp
          optimize_cli_test.cpp
          plan_calibration_cli_test.cpp
          provenance_cli_test.cpp
          simulate_metrology_cli_test.cpp
          terminal_width_cli_test.cpp
  LINK hexapod::io)
add_dependencies(hexapod_cli_tests hexapod)
# The layering itself: every #include under src/hexapod against the layer table of
# docs/architecture.md.
hexapod_add_tests(architecture SOURCES layers_test.cpp)

# cmake --install into a scratch prefix, then build and run tests/consumer against it, with this
# build's compiler (and, in the sanitized build, its sanitizers: the installed library needs
# their runtimes); and configure tests/subproject, hexapod added with add_subdirectory.
add_test(NAME InstallAndConsume
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DHEXAPOD_SOURCE=${PROJECT_SOURCE_DIR}
                 -DDESIGN=${PROJECT_SOURCE_DIR}/configs/decam-configuration-2.yaml
                 -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/install_and_consume
                 -DCONSUMER_CXX=${CMAKE_CXX_COMPILER} -DSANITIZE=${HEXAPOD_SANITIZE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/install_and_consume.cmake)

# libFuzzer targets (HEXAPOD_BUILD_FUZZERS, clang): one per loader, run by .ci/fuzz.
if(HEXAPOD_BUILD_FUZZERS)
  foreach(name design_loader_fuzz metrology_reader_fuzz problem_loader_fuzz
               requirements_loader_fuzz target_csv_reader_fuzz target_survey_loader_fuzz)
    add_executable(${name} fuzz/${name}.cpp)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
    target_link_libraries(${name} PRIVATE hexapod::io)
    hexapod_target_options(${name})
    target_compile_definitions(${name} PRIVATE HEXAPOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
