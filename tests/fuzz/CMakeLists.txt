# Fuzz harnesses: tests/fuzz/fuzz_<parser>.cc, seed corpus tests/fuzz/corpus/<parser>/.
#   BRAVER_FUZZ=ON (clang, scripts/fuzz): fuzz_<parser>, a libFuzzer program.
#   every build: fuzz_replay_<parser>, the harness with replay_main.cc, and a ctest that feeds it
#   every corpus input once (the found crashes stay fixed; in the shared sanitizer and fuzz tree
#   too, so that its suite is the whole suite).
set(_fuzz_targets
    disturbance braver_plants
    controller_config braver_diagrams
    diagram_spec braver_diagrams
    urdf braver_model
    model_state braver_app_lib
    sweep_file braver_sweeps)
list(LENGTH _fuzz_targets _n)
math(EXPR _last "${_n} - 1")
foreach(i RANGE 0 ${_last} 2)
  math(EXPR j "${i} + 1")
  list(GET _fuzz_targets ${i} name)
  list(GET _fuzz_targets ${j} lib)
  if(BRAVER_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cc)
    # libFuzzer's link puts libstdc++ before a shared sanitizer runtime, which must come first:
    # the fuzzers link the runtime statically (after the tree's -shared-libsan, so it wins).
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer -static-libsan)
    target_link_libraries(fuzz_${name} PRIVATE ${lib})
  endif()
  add_executable(fuzz_replay_${name} fuzz_${name}.cc replay_main.cc)
  target_link_libraries(fuzz_replay_${name} PRIVATE ${lib})
  add_test(NAME fuzz_replay_${name} COMMAND fuzz_replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz_replay_${name} PROPERTIES WORKING_DIRECTORY ${CMAKE_BINARY_DIR} TIMEOUT 120)
endforeach()
