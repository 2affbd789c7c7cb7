# The Python module `braver`: a package build/python/braver/ holding the compiled extension
# _braver (pybind11; one binding file per C++ layer) and the pure-Python part (python/braver/*.py,
# copied at build time). Built for Debian's /usr/bin/python3, which has numpy, matplotlib and
# pytest (the python3 first on PATH may be another interpreter). Use it with
#   PYTHONPATH=build/python /usr/bin/python3 script.py     or     ./braver python script.py
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)

set(BRAVER_PYTHON_PACKAGE ${CMAKE_BINARY_DIR}/python/braver)
# One translation unit per layer, so that a change recompiles one file.
pybind11_add_module(_braver MODULE NO_EXTRAS
  module.cc
  framework_bindings.cc
  blocks_bindings.cc
  plants_bindings.cc
  diagrams_bindings.cc
  port_values.cc
  py_simulator.cc
  python_system.cc)
target_link_libraries(_braver PRIVATE braver_diagrams)
set_target_properties(_braver PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${BRAVER_PYTHON_PACKAGE})

file(GLOB _py CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/braver/*.py)
set(_copied)
foreach(f ${_py})
  get_filename_component(n ${f} NAME)
  add_custom_command(OUTPUT ${BRAVER_PYTHON_PACKAGE}/${n}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${BRAVER_PYTHON_PACKAGE}/${n}
    DEPENDS ${f} COMMENT "python package: ${n}")
  list(APPEND _copied ${BRAVER_PYTHON_PACKAGE}/${n})
endforeach()
add_custom_target(braver_python ALL DEPENDS _braver ${_copied})

# pytest files under tests/python (one ctest test per file) and the examples, run with the
# built package importable and the CLI at BRAVER_EXE (the tests compare the module with it).
set(_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "BRAVER_EXE=$<TARGET_FILE:braver>"
         "MPLBACKEND=Agg" "PYTHONDONTWRITEBYTECODE=1")
if(BRAVER_SANITIZE OR BRAVER_FUZZ)
  # The instrumented _braver needs the sanitizer runtime loaded first (cmake/sanitize.cmake); the
  # interpreter's own allocations outlive it, so leaks are not checked in these tests.
  list(APPEND _env "LD_PRELOAD=${BRAVER_ASAN_RUNTIME}" "ASAN_OPTIONS=detect_leaks=0")
endif()
file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/python/test_*.py)
foreach(t ${_tests})
  get_filename_component(stem ${t} NAME_WE)
  add_test(NAME python_${stem} COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t})
  set_tests_properties(python_${stem} PROPERTIES ENVIRONMENT "${_env}" TIMEOUT 300
                       WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()
