# Only this folder's sources include Simbody headers; they are built with NDEBUG undefined (see
# the top-level CMakeLists.txt and shared/TOOLCHAIN.md). Public headers here never include Simbody.
braver_library(braver_plants braver_framework SimTKsimbody SimTKmath SimTKcommon urdfdom::urdfdom_model)
get_target_property(_type braver_plants TYPE)
if(NOT _type STREQUAL "INTERFACE_LIBRARY")
  target_compile_options(braver_plants PRIVATE -UNDEBUG)
endif()
