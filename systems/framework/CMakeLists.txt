braver_library(braver_framework Eigen3::Eigen yaml-cpp PkgConfig::GVC)
