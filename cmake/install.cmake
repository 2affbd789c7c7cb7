# Installation: `cmake --install build --prefix P` gives
#   P/bin/braver                                  the command-line program
#   P/lib/libbraver_*.a                           the libraries
#   P/include/braver/<folder>/*.h                 their headers (#include "systems/framework/system.h")
#   P/share/braver/{plants/models,diagrams/config,diagrams/specs,scripts}   the data the program reads
#   P/lib/cmake/braver/braverConfig.cmake         find_package(braver CONFIG): braver::framework,
#                                                 braver::primitives, braver::model, ..., braver::diagrams, braver::app
include(CMakePackageConfigHelpers)

install(TARGETS braver RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/plants/models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/braver/plants/models)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/diagrams/config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/braver/diagrams/config)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/diagrams/specs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/braver/diagrams/specs)
if(EXISTS ${CMAKE_SOURCE_DIR}/diagrams/sweeps)
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/diagrams/sweeps/ DESTINATION ${CMAKE_INSTALL_DATADIR}/braver/diagrams/sweeps)
endif()
install(PROGRAMS ${CMAKE_SOURCE_DIR}/scripts/plot_log.py ${CMAKE_SOURCE_DIR}/scripts/report_figures.py
        ${CMAKE_SOURCE_DIR}/scripts/plot_push_map.py ${CMAKE_SOURCE_DIR}/scripts/plot_sweep.py DESTINATION ${CMAKE_INSTALL_DATADIR}/braver/scripts)
install(FILES ${CMAKE_SOURCE_DIR}/reports/paper_results.yaml DESTINATION ${CMAKE_INSTALL_DATADIR}/braver/reports)

install(EXPORT braverTargets NAMESPACE braver:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/braver)
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/braverConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/braverConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/braver
                              PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/braverConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/braverConfig.cmake ${CMAKE_BINARY_DIR}/braverConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/braver)
