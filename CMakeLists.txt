cmake_minimum_required(VERSION 3.25)
project(braver VERSION 0.8.0 LANGUAGES CXX C)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

option(BRAVER_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(BRAVER_BENCHMARKS "Build the Google Benchmark programs under tests/bench" ON)
option(BRAVER_PYTHON "Build the Python module braver (python/, pybind11)" ON)
option(BRAVER_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(BRAVER_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; scripts/fuzz)" OFF)
include(cmake/sanitize.cmake)  # BRAVER_SANITIZE, BRAVER_FUZZ: the instrumented trees
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(BRAVER_WERROR)
  add_compile_options(-Werror)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Simbody REQUIRED)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc libcgraph)
find_package(mujoco REQUIRED)
# Debian's MuJoCo target names a non-existent include dir (see shared/TOOLCHAIN.md).
get_target_property(_mj_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
if(_mj_inc)
  list(FILTER _mj_inc EXCLUDE REGEX "qhull")
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mj_inc}")
endif()

# Translation units that include Simbody headers must be built with NDEBUG undefined: Debian's
# Simbody was built without NDEBUG and its class layouts differ otherwise (TOOLCHAIN.md).
function(braver_simbody_sources)
  set_source_files_properties(${ARGN} DIRECTORY ${CMAKE_SOURCE_DIR} PROPERTIES COMPILE_OPTIONS "-UNDEBUG")
endfunction()

# Everything includes from the repository root: #include "systems/framework/system.h".
include_directories(${CMAKE_SOURCE_DIR})

# braver_library(NAME [PUBLIC deps...]): a library from every .cc file of the current folder,
# installed with its headers (include/braver/<folder>/) and exported as braver::<NAME without
# the braver_ prefix> (braver_framework -> braver::framework).
function(braver_library name)
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
  if(_srcs)
    add_library(${name} STATIC ${_srcs})
    set(_scope PUBLIC)
  else()
    add_library(${name} INTERFACE)
    set(_scope INTERFACE)
  endif()
  target_link_libraries(${name} ${_scope} ${ARGN})
  # The Python module links these static libraries into a shared object.
  if(_srcs AND BRAVER_PYTHON)
    set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
  target_include_directories(${name} ${_scope} $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/braver>)
  string(REGEX REPLACE "^braver_" "" _export ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${_export})
  add_library(braver::${_export} ALIAS ${name})
  install(TARGETS ${name} EXPORT braverTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  file(RELATIVE_PATH _rel ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/braver/${_rel}
          FILES_MATCHING PATTERN "*.h" PATTERN "models" EXCLUDE PATTERN "config" EXCLUDE
          PATTERN "specs" EXCLUDE PATTERN "sweeps" EXCLUDE PATTERN "node_modules" EXCLUDE)
endfunction()

enable_testing()
add_subdirectory(systems/framework)
add_subdirectory(sweeps)
add_subdirectory(systems/primitives)
add_subdirectory(solvers)
add_subdirectory(plants)
add_subdirectory(systems/sensors)
add_subdirectory(systems/common)
add_subdirectory(systems/controllers)
add_subdirectory(systems/estimators)
add_subdirectory(diagrams)
add_subdirectory(reports)
add_subdirectory(apps)
if(BRAVER_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(tests)
include(cmake/install.cmake)
