braver_library(braver_framework Eigen3::Eigen yaml-cpp PkgConfig::GVC)
# The one translation unit that knows the source tree (the data folder of a build run in place).
set_property(SOURCE data_path.cc APPEND PROPERTY COMPILE_DEFINITIONS BRAVER_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
