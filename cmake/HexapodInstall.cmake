# cmake --install: the executable, every layer's library and headers (include/hexapod/<layer>/,
# included as "hexapod/<layer>/name.hpp", as in the build), and a package config, so that
# find_package(hexapod) gives the targets hexapod::core, ::analysis, ::solvers, ::design,
# ::calibration and ::io, as in the build tree (tests/consumer is such a project).
include(CMakePackageConfigHelpers)
get_property(layers GLOBAL PROPERTY HEXAPOD_LAYERS)
install(TARGETS hexapod RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(layer ${layers})
  install(TARGETS hexapod_${layer} EXPORT hexapodTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY src/hexapod/${layer} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hexapod
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(EXPORT hexapodTargets NAMESPACE hexapod:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexapod)
configure_package_config_file(cmake/hexapodConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/hexapodConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexapod)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hexapodConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hexapodConfig.cmake
              ${PROJECT_BINARY_DIR}/hexapodConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexapod)
