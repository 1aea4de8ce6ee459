# io: the YAML and CSV readers, and every writer (text, JSON, Markdown, CSV, figures, HTML). The
# built-in default design and requirement set are the shipped files, compiled in so that the
# binary and configs/ cannot disagree.
set(default_config ${PROJECT_SOURCE_DIR}/configs/decam-configuration-2.yaml)
set(default_requirements ${PROJECT_SOURCE_DIR}/configs/requirements/decam-rfi.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${default_config}
                                                             ${default_requirements})
file(READ ${default_config} HEXAPOD_DEFAULT_CONFIG_TEXT)
file(READ ${default_requirements} HEXAPOD_DEFAULT_REQUIREMENTS_TEXT)
configure_file(builtin_inputs.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_inputs.cpp @ONLY)

# The source revision (io/build_revision.hpp), regenerated at every build but replaced only when it
# changed; compiled on its own, outside the unity file, so a new revision recompiles one line.
find_package(Git QUIET)
set(build_revision_cpp ${CMAKE_CURRENT_BINARY_DIR}/build_revision.cpp)
add_custom_target(
  hexapod_build_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DGIT=${GIT_EXECUTABLE}
          -DOUTPUT=${build_revision_cpp} -P ${PROJECT_SOURCE_DIR}/cmake/HexapodRevision.cmake
  BYPRODUCTS ${build_revision_cpp}
  VERBATIM)
set_source_files_properties(${build_revision_cpp} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
hexapod_layer(
  io
  SOURCES analysis_report.cpp
          analysis_markdown.cpp
          analysis_results.cpp
          calibration_figures.cpp
          calibration_report.cpp
          calibration_results.cpp
          calibration_warnings.cpp
          check_figures.cpp
          check_report.cpp
          check_results.cpp
          check_row_text.cpp
          csv_reader.cpp
          design_loader.cpp
          design_writer.cpp
          display_columns.cpp
          display_units.cpp
          elastic_figures.cpp
          elastic_report.cpp
          figure_style.cpp
          file_kinds.cpp
          force_figures.cpp
          format.cpp
          frame_text.cpp
          html_report.cpp
          input_file.cpp
          kinematics_report.cpp
          layout_figures.cpp
          markdown_table.cpp
          markdown_width.cpp
          metrology_csv.cpp
          null_direction_text.cpp
          optimize_json.cpp
          optimize_report.cpp
          optimize_results.cpp
          orientation_conventions.cpp
          output_dir.cpp
          plan_report.cpp
          plan_results.cpp
          plot.cpp
          problem_loader.cpp
          quantity.cpp
          quoted.cpp
          reading_units.cpp
          reproduction.cpp
          reproduction_steps.cpp
          reproduction_results.cpp
          requirements_loader.cpp
          ring_loads_report.cpp
          run_provenance.cpp
          series_csv.cpp
          sha256.cpp
          simulation_json.cpp
          simulation_results.cpp
          target_csv.cpp
          target_report.cpp
          target_survey.cpp
          text_wrap.cpp
          truth_report.cpp
          yaml_aliases.cpp
          yaml_document.cpp
          ${CMAKE_CURRENT_BINARY_DIR}/builtin_inputs.cpp
          ${build_revision_cpp}
  PUBLIC hexapod::design hexapod::calibration yaml-cpp nlohmann_json::nlohmann_json)
add_dependencies(hexapod_io hexapod_build_revision)
target_compile_definitions(hexapod_io PUBLIC HEXAPOD_VERSION="${PROJECT_VERSION}")
