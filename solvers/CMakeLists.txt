braver_library(braver_solvers Eigen3::Eigen PkgConfig::IPOPT)
if(TARGET braver_solvers AND NOT "${IPOPT_CFLAGS_OTHER}" MATCHES "HAVE_CSTDDEF")
  target_compile_definitions(braver_solvers PUBLIC HAVE_CSTDDEF)
endif()
