# Only this folder's sources include Simbody headers; they are built with NDEBUG undefined (see
# the top-level CMakeLists.txt and shared/TOOLCHAIN.md). Public headers here never include Simbody.
# MuJoCo is the second engine (MujocoPlant) and the dynamics check of tests/plants.
braver_library(braver_plants braver_framework SimTKsimbody SimTKmath SimTKcommon urdfdom::urdfdom_model
               mujoco::mujoco)
get_target_property(_type braver_plants TYPE)
if(NOT _type STREQUAL "INTERFACE_LIBRARY")
  target_compile_options(braver_plants PRIVATE -UNDEBUG)
endif()
# Simbody 3.7's headers do not compile as C++20 (ambiguous reversed operator== candidates), so
# the sources that include them are C++17. The headers of this folder are C++17/20 clean.
set_property(SOURCE simbody_builder.cc simbody_plant.cc APPEND PROPERTY COMPILE_OPTIONS
             -std=c++17 -Wno-deprecated-declarations)
