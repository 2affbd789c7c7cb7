# The instrumented trees (included by the top-level CMakeLists.txt before any target).
#
#   BRAVER_SANITIZE=ON: ASan (with LeakSanitizer) + UBSan, halting at UBSan's first report, -O1
#     with line tables only (-g1: enough for the stack traces of the reports).
#   BRAVER_FUZZ=ON (clang): the code the parsers run instrumented for libFuzzer's coverage
#     (-fsanitize=fuzzer-no-link; BRAVER_FUZZ_COVERAGE_DIRS and _SOURCES below); tests/fuzz adds
#     the fuzz_<parser> programs. The tick path (solvers, controllers, estimators, sensors, the
#     plants' dynamics) stays without coverage: its counters and comparison hooks made the
#     sanitized suite 2.5x slower (solvers_dense_qp_solver_test, -O1: 7.3 s of CPU with them,
#     2.9 s without; the normal build 0.43 s), and no fuzzed input reaches it.
#   Both (scripts/sanitize-tree, build-sanitize/): ONE clang tree serves the sanitized suite and
#     the fuzz harnesses, so CI builds one extra tree, not two.
#
# With clang the sanitizer runtime is linked as a shared library (-shared-libsan, found through
# an rpath): the Python module's tests load the instrumented _braver into /usr/bin/python3 with
# that same runtime preloaded (python/CMakeLists.txt), and the `braver` program they start
# inherits the preload, which only a shared runtime tolerates.
#
# BRAVER_TEST_PCH=ON: every test program reuses one precompiled header of the heavy third-party
# headers (gtest, gmock, Eigen, the standard library), tests/sanitize/test_pch.h.
option(BRAVER_TEST_PCH "Precompile the test programs' third-party headers once (tests/sanitize/test_pch.h)" OFF)
if(BRAVER_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "BRAVER_FUZZ=ON needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()
set(BRAVER_SANITIZE_OPT "-O1" CACHE STRING "Optimization level of the instrumented tree's libraries")
if(BRAVER_SANITIZE OR BRAVER_FUZZ)
  set(CMAKE_CXX_FLAGS_RELEASE "${BRAVER_SANITIZE_OPT} -g1 -DNDEBUG")
  set(CMAKE_C_FLAGS_RELEASE "${BRAVER_SANITIZE_OPT} -g1 -DNDEBUG")
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  # BRAVER_SANITIZE_LINK_FLAGS: what a program linking these libraries needs (also the install
  # test's consumer project, tests/install/install_test.cmake).
  set(BRAVER_SANITIZE_LINK_FLAGS -fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libclang_rt.asan-x86_64.so
                    OUTPUT_VARIABLE BRAVER_ASAN_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT EXISTS "${BRAVER_ASAN_RUNTIME}")
      message(FATAL_ERROR "clang's shared ASan runtime is missing (${BRAVER_ASAN_RUNTIME}): install libclang-rt-14-dev (scripts/setup --test)")
    endif()
    get_filename_component(_braver_rt_dir ${BRAVER_ASAN_RUNTIME} DIRECTORY)
    list(APPEND BRAVER_SANITIZE_LINK_FLAGS -shared-libsan -Wl,-rpath,${_braver_rt_dir})
  else()
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                    OUTPUT_VARIABLE BRAVER_ASAN_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
  endif()
  add_link_options(${BRAVER_SANITIZE_LINK_FLAGS})
endif()

# Coverage for the fuzzers (BRAVER_FUZZ=ON): whole libraries (folders relative to the source root,
# braver_library and apps/) and single sources of the others, every file a fuzzed parser runs
# (tests/fuzz: the URDF loader, the disturbance grammar, the plant and controller configs and
# their checks, diagram specs and the block parameters, the sweep file, the model state JSON).
set(BRAVER_FUZZ_COVERAGE_DIRS systems/framework systems/primitives diagrams sweeps apps)
set(BRAVER_FUZZ_COVERAGE_SOURCES systems/model/urdf_model.cc plants/disturbance_spec.cc plants/plant_config.cc
    plants/model_error.cc plants/register_plant_blocks.cc systems/controllers/controller_config_check.cc
    systems/controllers/register_controller_blocks.cc systems/estimators/register_estimator_blocks.cc
    systems/sensors/register_sensor_blocks.cc)
# braver_fuzz_coverage(TARGET): called for every library (braver_library, apps/CMakeLists.txt).
function(braver_fuzz_coverage target)
  if(NOT BRAVER_FUZZ)
    return()
  endif()
  file(RELATIVE_PATH _rel ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  if(_rel IN_LIST BRAVER_FUZZ_COVERAGE_DIRS)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
    return()
  endif()
  foreach(f ${BRAVER_FUZZ_COVERAGE_SOURCES})
    get_filename_component(_dir ${f} DIRECTORY)
    if(_dir STREQUAL _rel)
      if(NOT EXISTS ${CMAKE_SOURCE_DIR}/${f})
        message(FATAL_ERROR "cmake/sanitize.cmake: BRAVER_FUZZ_COVERAGE_SOURCES names ${f}, which does not exist")
      endif()
      set_property(SOURCE ${CMAKE_SOURCE_DIR}/${f} APPEND PROPERTY COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
    endif()
  endforeach()
endfunction()

# CMAKE_UNITY_BUILD=ON (scripts/sanitize-tree): each library compiles as a few large sources.
# These sources have a file-local helper whose name another source of the same library also
# uses for a different helper (kInf, Num, Gram, TruncatedInverse); they stay translation units
# of their own. (Sources with their own compile options, e.g. plants' Simbody ones, are never
# merged by CMake.)
set(BRAVER_UNITY_SEPARATE solvers/qp_problem.cc systems/controllers/trunk_planner.cc
    systems/controllers/task_hierarchy.cc apps/push_map_command.cc diagrams/walk_summary.cc)
function(braver_unity_separate)
  foreach(f ${BRAVER_UNITY_SEPARATE})
    get_filename_component(_dir ${CMAKE_SOURCE_DIR}/${f} DIRECTORY)
    set_source_files_properties(${CMAKE_SOURCE_DIR}/${f} DIRECTORY ${_dir} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  endforeach()
endfunction()
if(CMAKE_UNITY_BUILD)
  cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL braver_unity_separate)
endif()
