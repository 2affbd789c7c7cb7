# One GoogleTest executable per test file: tests/<folder>/<name>_test.cc -> <folder>_<name>_test,
# linked against that folder's library. New test files are picked up on the next build.
function(braver_add_tests folder)
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
  foreach(src ${_srcs})
    get_filename_component(stem ${src} NAME_WE)
    set(exe ${folder}_${stem})
    add_executable(${exe} ${src})
    target_link_libraries(${exe} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main GTest::gmock)
    if(BRAVER_TEST_PCH)
      target_precompile_headers(${exe} REUSE_FROM braver_test_pch)
    endif()
    add_test(NAME ${exe} COMMAND ${exe})
    set_tests_properties(${exe} PROPERTIES WORKING_DIRECTORY ${CMAKE_BINARY_DIR} TIMEOUT 600)
  endforeach()
endfunction()

if(BRAVER_TEST_PCH)
  # One precompiled header every test program reuses (cmake/sanitize.cmake, tests/sanitize/).
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cc "// the precompiled header's own object\n")
  add_library(braver_test_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cc)
  target_link_libraries(braver_test_pch PRIVATE Eigen3::Eigen GTest::gtest GTest::gmock)
  target_precompile_headers(braver_test_pch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/sanitize/test_pch.h)
endif()
braver_add_tests(framework braver_framework)
braver_add_tests(primitives braver_primitives braver_framework)
braver_add_tests(solvers braver_solvers)
braver_add_tests(plants braver_plants braver_framework)
braver_add_tests(sensors braver_sensors braver_plants braver_framework)
braver_add_tests(controllers braver_controllers)
braver_add_tests(estimators braver_estimators)
braver_add_tests(diagrams braver_diagrams)
braver_add_tests(apps braver_app_lib)
braver_add_tests(sweeps braver_sweeps)
# The sweep tests run the braver executable; the Slurm one starts daemons (a timeout stops it).
add_dependencies(apps_sweep_command_test braver)
add_dependencies(apps_sweep_slurm_test braver)
add_dependencies(apps_push_map_command_test braver)
set_tests_properties(apps_sweep_slurm_test PROPERTIES TIMEOUT 180)
set_tests_properties(apps_sweep_command_test PROPERTIES TIMEOUT 300)
# The replay page's browser tests decode Chromium's screenshots with libpng; each starts Chromium
# 2-7 times (~10 s each; 160 s for the replay page test on a loaded 2-core machine).
find_package(PNG REQUIRED)
target_link_libraries(apps_replay_page_test PRIVATE PNG::PNG)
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
