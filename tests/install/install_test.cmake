# ctest: installs this build into a temporary prefix, builds the consumer project (tests/install/
# consumer) against it with find_package(braver CONFIG), runs it with the installed data folder,
# and runs the installed program from another folder (it must find its data next to itself).
# Arguments: -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DCXX_COMPILER=... (this build's) and
# -DLINK_FLAGS=... (a sanitizer build's runtime, cmake/sanitize.cmake; empty otherwise).
cmake_minimum_required(VERSION 3.25)
set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY ${WORK_DIR})
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f bin/braver lib/cmake/braver/braverConfig.cmake share/braver/plants/models/braver.urdf
          share/braver/diagrams/config/controller.yaml share/braver/diagrams/specs/closed_loop.yaml
          share/braver/scripts/plot_log.py include/braver/systems/framework/system.h
          include/braver/systems/common/gait_state.h include/braver/systems/model/robot_model.h include/braver/diagrams/walk_run.h)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "the install lacks ${f}")
  endif()
endforeach()

# The consumer sees only the prefix (and the system's packages).
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install/consumer -B ${WORK_DIR}/consumer
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
    "-DCMAKE_EXE_LINKER_FLAGS=${LINK_FLAGS}")
run(${CMAKE_COMMAND} --build ${WORK_DIR}/consumer -j 2)
run(${CMAKE_COMMAND} -E env BRAVER_DATA_DIR=${prefix}/share/braver ${WORK_DIR}/consumer/consumer)
message(STATUS "${last_output}")
if(NOT last_output MATCHES "data folder: ${prefix}/share/braver")
  message(FATAL_ERROR "the consumer did not use the installed data folder:\n${last_output}")
endif()

# The installed program, run from another folder with no environment hint, finds its own data.
run(${CMAKE_COMMAND} -E env --unset=BRAVER_DATA_DIR ${prefix}/bin/braver --version)
if(NOT last_output MATCHES "data: ${prefix}/share/braver")
  message(FATAL_ERROR "the installed braver does not read its installed data:\n${last_output}")
endif()
run(${CMAKE_COMMAND} -E env --unset=BRAVER_DATA_DIR ${prefix}/bin/braver run walk --duration 1
    --out ${WORK_DIR}/walk)
if(NOT EXISTS ${WORK_DIR}/walk/summary.json)
  message(FATAL_ERROR "the installed braver wrote no summary.json")
endif()
message(STATUS "install test: all checks hold")
