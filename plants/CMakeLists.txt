# The engines (Simbody, MuJoCo), contact, terrain, props and disturbances, on the model layer
# (systems/model). Only this folder's sources include Simbody headers; they are built with NDEBUG
# undefined (see the top-level CMakeLists.txt and shared/TOOLCHAIN.md). Public headers here never
# include Simbody, so Simbody is private. MuJoCo is the second engine (MujocoPlant) and the
# dynamics check of tests/plants; it stays public: mujoco_urdf_loader.h (and mujoco_builder.h,
# which includes it) hands out mjModel/mjData (MjModelPtr, MjDataPtr, LoadText, FootGeom), used
# by tests/plants' MuJoCo reference.
braver_library(braver_plants braver_model braver_framework mujoco::mujoco)
target_link_libraries(braver_plants PRIVATE SimTKsimbody SimTKmath SimTKcommon)
get_target_property(_type braver_plants TYPE)
if(NOT _type STREQUAL "INTERFACE_LIBRARY")
  target_compile_options(braver_plants PRIVATE -UNDEBUG)
endif()
# Simbody 3.7's headers do not compile as C++20 (ambiguous reversed operator== candidates), so
# the sources that include them are C++17. The headers of this folder are C++17/20 clean.
set_property(SOURCE simbody_builder.cc simbody_plant.cc APPEND PROPERTY COMPILE_OPTIONS
             -std=c++17 -Wno-deprecated-declarations)
