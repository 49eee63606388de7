# SPDX-License-Identifier: MIT
# The install components: from the built tree BUILD, "command" installs bin/submoments alone
# and "generator" bin/submoments-generate with its imported target, each answering --version
# with VERSION from where it was installed; "development" installs no program. A tree that is
# only configured (headers only: without the compiled kernels, which would need a build)
# installs too, and with SUBMOMENTS_INSTALL=OFF installs nothing.
# cmake -DSOURCE=... -DBUILD=... -DWORK=... -DVERSION=... -DWITH_GENERATOR=ON|OFF
#       -DGENERATOR=... -DCXX_COMPILER=... [-DMAKE_PROGRAM=...] -P check_install.cmake
cmake_minimum_required(VERSION 3.16)
file(REMOVE_RECURSE ${WORK})

function(install_component component prefix)
  execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --component ${component} --prefix ${prefix}
                  RESULT_VARIABLE _installed OUTPUT_QUIET)
  if(NOT _installed EQUAL 0)
    message(FATAL_ERROR "cmake --install --component ${component} failed")
  endif()
endfunction()

function(expect_files prefix)
  file(GLOB_RECURSE _files LIST_DIRECTORIES false RELATIVE ${prefix} ${prefix}/*)
  list(SORT _files)
  set(_expected ${ARGN})
  list(SORT _expected)
  if(NOT _files STREQUAL _expected)
    message(FATAL_ERROR "installed in ${prefix}:\n  ${_files}\nexpected:\n  ${_expected}")
  endif()
endfunction()

function(expect_version program)
  get_filename_component(_name ${program} NAME)
  execute_process(COMMAND ${program} --version RESULT_VARIABLE _status OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  if(NOT _status EQUAL 0 OR NOT _out STREQUAL "${_name} ${VERSION}\n" OR NOT _err STREQUAL "")
    message(FATAL_ERROR "${program} --version: status ${_status}, output \"${_out}\", errors \"${_err}\"; "
                        "expected \"${_name} ${VERSION}\"")
  endif()
endfunction()

install_component(command ${WORK}/command)
expect_files(${WORK}/command bin/submoments)
expect_version(${WORK}/command/bin/submoments)

if(WITH_GENERATOR)
  install_component(generator ${WORK}/generator)
  file(GLOB_RECURSE _generator_files LIST_DIRECTORIES false RELATIVE ${WORK}/generator ${WORK}/generator/*)
  if(NOT "bin/submoments-generate" IN_LIST _generator_files
     OR NOT "share/cmake/submoments/submoments-generator-targets.cmake" IN_LIST _generator_files)
    message(FATAL_ERROR "the generator component installed: ${_generator_files}")
  endif()
  expect_version(${WORK}/generator/bin/submoments-generate)
endif()

install_component(development ${WORK}/development)
if(EXISTS ${WORK}/development/bin)
  file(GLOB _programs ${WORK}/development/bin/*)
  message(FATAL_ERROR "the development component installed programs: ${_programs}")
endif()
foreach(_file include/submoments/submoments.hpp share/cmake/submoments/submoments-config.cmake
              share/cmake/submoments/submoments-gmp.cmake share/pkgconfig/submoments.pc)
  if(NOT EXISTS ${WORK}/development/${_file})
    message(FATAL_ERROR "the development component did not install ${_file}")
  endif()
endforeach()

# A configured, unbuilt tree of the headers alone.
set(_options -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
if(MAKE_PROGRAM)
  list(APPEND _options -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM})
endif()
execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK}/headers -G ${GENERATOR} ${_options}
          -DSUBMOMENTS_BUILD_TESTS=OFF -DSUBMOMENTS_BUILD_GENERATOR=OFF -DSUBMOMENTS_BUILD_BENCH=OFF
          -DSUBMOMENTS_BUILD_CLI=OFF -DSUBMOMENTS_BUILD_COMPILED=OFF
  RESULT_VARIABLE _configured OUTPUT_QUIET)
if(NOT _configured EQUAL 0)
  message(FATAL_ERROR "configuring the headers alone failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --install ${WORK}/headers --prefix ${WORK}/headers-prefix
                RESULT_VARIABLE _installed OUTPUT_QUIET)
if(NOT _installed EQUAL 0 OR NOT EXISTS ${WORK}/headers-prefix/include/submoments/submoments.hpp)
  message(FATAL_ERROR "cmake --install of a configured, unbuilt tree failed")
endif()
if(EXISTS ${WORK}/headers-prefix/bin)
  message(FATAL_ERROR "a tree without the command and the generator installed programs")
endif()

# Without the install rules.
execute_process(COMMAND ${CMAKE_COMMAND} -DSUBMOMENTS_INSTALL=OFF ${WORK}/headers
                RESULT_VARIABLE _configured OUTPUT_QUIET)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${WORK}/headers --prefix ${WORK}/nothing
                RESULT_VARIABLE _installed OUTPUT_QUIET)
if(NOT _configured EQUAL 0 OR NOT _installed EQUAL 0)
  message(FATAL_ERROR "a tree configured with SUBMOMENTS_INSTALL=OFF did not configure or install")
endif()
if(EXISTS ${WORK}/nothing)
  expect_files(${WORK}/nothing)
endif()
