# Installation and the CMake package (issue 13): cmake --install build --prefix P gives
#   P/bin/gts                                 the command-line program
#   P/lib/libgts_<layer>.a                    one static library per layer
#   P/include/gts/<layer>/*.hpp               headers: #include <gts/sim/simulate.hpp>
#   P/lib/cmake/gts/gtsConfig.cmake (+ version, targets)   find_package(gts [COMPONENTS ...])
# Targets gts::<layer> (model, control, sim, analysis, tune, identify, io, report), gts::core
# (model + control + sim + analysis: Eigen only) and gts::gts (everything); the same alias
# names exist in the build tree. Solver libraries stay private to their layers (static
# libraries carry them as link-only dependencies).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(GTS_LAYER_TARGETS gts_model gts_control gts_sim gts_analysis gts_tune gts_identify gts_io
                      gts_report)
foreach(t ${GTS_LAYER_TARGETS} gts_core)
  string(REPLACE "gts_" "" short ${t})
  set_target_properties(${t} PROPERTIES EXPORT_NAME ${short})
  add_library(gts::${short} ALIAS ${t})
endforeach()
set_target_properties(gts PROPERTIES EXPORT_NAME gts)

install(TARGETS ${GTS_LAYER_TARGETS} gts_core gts
        EXPORT gtsTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} ${CMAKE_INSTALL_INCLUDEDIR}/gts)
install(TARGETS gts_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/src/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gts
        FILES_MATCHING PATTERN "*.hpp"
        PATTERN "cli" EXCLUDE)
install(EXPORT gtsTargets NAMESPACE gts:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gts)
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/gtsConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/gtsConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gts)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/gtsConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gtsConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/gtsConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gts)
