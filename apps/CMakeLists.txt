# braver_app_lib: the command-line program's logic (tested in tests/apps); braver: its main().
file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER _srcs EXCLUDE REGEX "main\\.cc$")
add_library(braver_app_lib STATIC ${_srcs})
target_link_libraries(braver_app_lib PUBLIC braver_diagrams CLI11::CLI11)
add_executable(braver main.cc)
target_link_libraries(braver PRIVATE braver_app_lib)
