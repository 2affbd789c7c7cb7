# braver_app_lib: the command-line program's logic (tested in tests/apps); braver: its main().
file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER _srcs EXCLUDE REGEX "main\\.cc$")
include(viewer/viewer.cmake)  # the replay page, embedded as build/apps/replay_template.cc
add_library(braver_app_lib STATIC ${_srcs} ${REPLAY_TEMPLATE_CC})
target_link_libraries(braver_app_lib PUBLIC braver_reports braver_diagrams braver_sweeps CLI11::CLI11)
braver_fuzz_coverage(braver_app_lib)
find_package(ZLIB REQUIRED)  # the replay page's packed log (ColumnPacker)
target_link_libraries(braver_app_lib PRIVATE ZLIB::ZLIB)
target_include_directories(braver_app_lib PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/braver>)
set_target_properties(braver_app_lib PROPERTIES EXPORT_NAME app_lib)
install(TARGETS braver_app_lib EXPORT braverTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/braver/apps
        FILES_MATCHING PATTERN "*.h" PATTERN "node_modules" EXCLUDE)

# The version and the commit for `braver --version`: regenerated at every build (the file is
# rewritten only when the commit changes, so nothing else rebuilds).
add_custom_target(braver_version_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUT=${CMAKE_BINARY_DIR}/generated/braver_version_info.h -P ${CMAKE_SOURCE_DIR}/cmake/version_info.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/braver_version_info.h
  COMMENT "" VERBATIM)
add_dependencies(braver_app_lib braver_version_header)
set_property(SOURCE version.cc APPEND PROPERTY INCLUDE_DIRECTORIES ${CMAKE_BINARY_DIR}/generated)

add_executable(braver main.cc)
target_link_libraries(braver PRIVATE braver_app_lib)
