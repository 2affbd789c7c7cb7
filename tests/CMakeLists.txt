# One GoogleTest executable per test file: tests/<folder>/<name>_test.cc -> <folder>_<name>_test,
# linked against that folder's library. New test files are picked up on the next build.
#
# BRAVER_TEST_FOLDER_PROGRAMS=ON (the sanitizer tree, scripts/sanitize-tree): one program per
# folder, <folder>_tests, holds the folder's test files, and each file is still its own ctest
# test, <folder>_<name>_test, running only that file's suites (--gtest_filter). It saves a link
# per file (a sanitized link costs 3-5 s). A file that replaces operator new/delete or counts
# allocations (tests/allocation_counter.h) stays a program of its own.
# A test's time limit (s): the sanitized tree runs a closed-loop walk at ~7-20x the CPU
# (diagrams_walk_loop_test, low_lag_estimation, walk_loop_mujoco and walk_startup take over 600 s).
if(BRAVER_SANITIZE)
  set(BRAVER_TEST_TIMEOUT 2400)
else()
  set(BRAVER_TEST_TIMEOUT 600)
endif()
option(BRAVER_TEST_FOLDER_PROGRAMS "One test program per tests/ folder, each file still its own ctest test" OFF)
# braver_test_program(OUT TEST): the program target that runs ctest test TEST.
function(braver_test_program out test)
  get_property(_t GLOBAL PROPERTY braver_test_program_${test})
  if(NOT _t)
    message(FATAL_ERROR "tests/CMakeLists.txt: no test named ${test}")
  endif()
  set(${out} ${_t} PARENT_SCOPE)
endfunction()
# BRAVER_TEST_CXX_FLAGS: extra flags for the test programs' own sources (and their precompiled
# header), e.g. -O0 in the sanitizer tree, where the libraries stay at -O1 and a test file costs
# half the compile at -O0 (tests/diagrams/walk_loop_test.cc: 10.7 -> 5.5 CPU-s).
set(BRAVER_TEST_CXX_FLAGS "" CACHE STRING "Extra compile flags of the test programs' own sources")
separate_arguments(_braver_test_cxx_flags UNIX_COMMAND "${BRAVER_TEST_CXX_FLAGS}")
function(braver_test_executable exe)
  add_executable(${exe} ${ARGN})
  target_compile_options(${exe} PRIVATE ${_braver_test_cxx_flags})
  if(BRAVER_TEST_PCH)
    target_precompile_headers(${exe} REUSE_FROM braver_test_pch)
  endif()
endfunction()
function(braver_add_tests folder)
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
  set(_merged)
  foreach(src ${_srcs})
    get_filename_component(stem ${src} NAME_WE)
    set(exe ${folder}_${stem})
    file(READ ${src} _text)
    if(BRAVER_TEST_FOLDER_PROGRAMS AND NOT _text MATCHES "operator (new|delete)|allocation_counter\\.h")
      # The file's test suites: TEST(S, ...), TEST_F(S, ...), TEST_P(S, ...) (instantiated as
      # Prefix/S.Name/i), TYPED_TEST(S, ...) (S/i.Name).
      string(REGEX MATCHALL "(^|\n)[ \t]*(TYPED_)?TEST(_F|_P)?\\([ \t\n]*[A-Za-z0-9_]+" _decls "${_text}")
      set(_suites)
      foreach(d ${_decls})
        string(REGEX REPLACE ".*\\([ \t\n]*" "" _s "${d}")
        list(APPEND _suites ${_s})
      endforeach()
      list(REMOVE_DUPLICATES _suites)
      if(NOT _suites)
        message(FATAL_ERROR "tests/CMakeLists.txt: found no TEST/TEST_F/TEST_P in ${src}")
      endif()
      set(_filter)
      foreach(_s ${_suites})
        list(APPEND _filter "${_s}.*" "*/${_s}.*" "${_s}/*")
      endforeach()
      list(JOIN _filter ":" _filter)
      list(APPEND _merged ${src})
      add_test(NAME ${exe} COMMAND $<TARGET_FILE:${folder}_tests> --gtest_filter=${_filter})
      # A filter that matched nothing would pass silently.
      set_tests_properties(${exe} PROPERTIES FAIL_REGULAR_EXPRESSION "Running 0 tests from")
      set_property(GLOBAL PROPERTY braver_test_program_${exe} ${folder}_tests)
    else()
      braver_test_executable(${exe} ${src})
      target_link_libraries(${exe} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main GTest::gmock)
      add_test(NAME ${exe} COMMAND ${exe})
      set_property(GLOBAL PROPERTY braver_test_program_${exe} ${exe})
    endif()
    set_tests_properties(${exe} PROPERTIES WORKING_DIRECTORY ${CMAKE_BINARY_DIR} TIMEOUT ${BRAVER_TEST_TIMEOUT})
  endforeach()
  if(_merged)
    braver_test_executable(${folder}_tests ${_merged})
    # The files keep their own file-local helpers (often of the same names): no unity build.
    set_target_properties(${folder}_tests PROPERTIES UNITY_BUILD OFF)
    target_link_libraries(${folder}_tests PRIVATE ${ARGN} GTest::gtest GTest::gtest_main GTest::gmock)
  endif()
endfunction()

if(BRAVER_TEST_PCH)
  # One precompiled header every test program reuses (cmake/sanitize.cmake, tests/sanitize/).
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cc "// the precompiled header's own object\n")
  add_library(braver_test_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cc)
  target_link_libraries(braver_test_pch PRIVATE Eigen3::Eigen GTest::gtest GTest::gmock)
  target_compile_options(braver_test_pch PRIVATE ${_braver_test_cxx_flags})
  target_precompile_headers(braver_test_pch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/sanitize/test_pch.h)
endif()
braver_add_tests(framework braver_framework)
braver_add_tests(primitives braver_primitives braver_framework)
braver_add_tests(solvers braver_solvers)
braver_add_tests(model braver_model braver_framework)
braver_add_tests(plants braver_plants braver_framework)
braver_add_tests(sensors braver_sensors braver_plants braver_framework)
braver_add_tests(controllers braver_controllers)
# The estimator tests run their blocks on a simulated robot (plants/braver_plant.h).
braver_add_tests(estimators braver_estimators braver_plants)
braver_add_tests(diagrams braver_diagrams)
braver_add_tests(apps braver_app_lib)
braver_add_tests(sweeps braver_sweeps)
# The sweep tests run the braver executable; the Slurm one starts daemons (a timeout stops it).
foreach(t apps_sweep_command_test apps_sweep_slurm_test apps_push_map_command_test)
  braver_test_program(_program ${t})
  add_dependencies(${_program} braver)
endforeach()
set_tests_properties(apps_sweep_slurm_test PROPERTIES TIMEOUT 180)
set_tests_properties(apps_sweep_command_test PROPERTIES TIMEOUT 300)
# The replay page's browser tests decode Chromium's screenshots with libpng; each starts Chromium
# 2-7 times (~10 s each; 160 s for the replay page test on a loaded 2-core machine).
find_package(PNG REQUIRED)
braver_test_program(_program apps_replay_page_test)
target_link_libraries(${_program} PRIVATE PNG::PNG)
set_tests_properties(apps_replay_page_test apps_view_command_test apps_replay_page_interaction_test PROPERTIES TIMEOUT 480)

if(BRAVER_BENCHMARKS)
  # tests/bench/bench_<name>.cc -> build/tests/bench/bench_<name>, run by `./braver bench <name>`.
  file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_*.cc)
  foreach(src ${_benches})
    get_filename_component(stem ${src} NAME_WE)
    add_executable(${stem} ${src})
    # Each benchmark links only the layer it measures.
    if(stem STREQUAL "bench_framework")
      set(_lib braver_framework)
    elseif(stem STREQUAL "bench_qp")
      set(_lib braver_solvers)
    elseif(stem STREQUAL "bench_plant")
      set(_lib braver_plants)
    elseif(stem STREQUAL "bench_sweeps")
      set(_lib braver_sweeps)
    else()
      set(_lib braver_diagrams)
    endif()
    target_link_libraries(${stem} PRIVATE ${_lib} benchmark::benchmark)
    set_target_properties(${stem} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bench)
  endforeach()
  add_dependencies(bench_sweeps braver)  # it runs the executable
  # The replay page's benchmark is a node script (playwright-core driving headless Chromium):
  # build/tests/bench/bench_viewer runs it, so `./braver bench viewer` finds it like the others.
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bench/bench_viewer
       "#!/bin/sh\nexec node ${CMAKE_CURRENT_SOURCE_DIR}/bench/replay_page.mjs ${CMAKE_BINARY_DIR}/apps/braver \"$@\"\n")
  file(CHMOD ${CMAKE_CURRENT_BINARY_DIR}/bench/bench_viewer PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
endif()

# The install and an external project using it (tests/install/install_test.cmake).
list(JOIN BRAVER_SANITIZE_LINK_FLAGS " " _consumer_link_flags)
add_test(NAME install_external_project
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_BINARY_DIR}/install_test -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 "-DLINK_FLAGS=${_consumer_link_flags}" -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.cmake)
set_tests_properties(install_external_project PROPERTIES TIMEOUT 600)

# Folders are layers: no include from a folder into one above it (scripts/check-layers).
add_test(NAME layers_check COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-layers ${CMAKE_SOURCE_DIR})
braver_add_tests(reports braver_reports GTest::gmock)

# libFuzzer harnesses (BRAVER_FUZZ=ON) or, in every other build, their corpus replayed as tests.
add_subdirectory(fuzz)
add_subdirectory(docs)
