# SPDX-License-Identifier: MIT
# The command is a tool of the source tree, not part of the installed package: a tree that
# is only configured (headers only: without the compiled kernels, which would need a build)
# installs, and installs no executable.
# cmake -DSOURCE=... -DWORK=... -DGENERATOR=... -DCXX_COMPILER=... [-DMAKE_PROGRAM=...] -P check_install.cmake
file(REMOVE_RECURSE ${WORK})
set(_options -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
if(MAKE_PROGRAM)
  list(APPEND _options -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM})
endif()
execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK}/build -G ${GENERATOR} ${_options}
          -DSUBMOMENTS_BUILD_TESTS=OFF -DSUBMOMENTS_BUILD_GENERATOR=OFF -DSUBMOMENTS_BUILD_BENCH=OFF
          -DSUBMOMENTS_BUILD_CLI=ON -DSUBMOMENTS_BUILD_COMPILED=OFF
  RESULT_VARIABLE _configured OUTPUT_QUIET)
if(NOT _configured EQUAL 0)
  message(FATAL_ERROR "configuring failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --install ${WORK}/build --prefix ${WORK}/prefix
                RESULT_VARIABLE _installed OUTPUT_QUIET)
if(NOT _installed EQUAL 0)
  message(FATAL_ERROR "cmake --install of a configured, unbuilt tree failed")
endif()
file(GLOB_RECURSE _programs ${WORK}/prefix/bin/*)
if(_programs)
  message(FATAL_ERROR "installed programs: ${_programs}")
endif()
