# SPDX-License-Identifier: MIT
# The CMake files configure with Clang as with GCC: the whole project (tests, command,
# benchmarks) configured, not built, with clang++ in WORK, without a CMake warning, and the
# warning flags given to GCC and Clang (a generator expression) reach Clang's command lines.
# cmake -DSOURCE=... -DWORK=... -DGENERATOR=... [-DMAKE_PROGRAM=...] -P clang_configure.cmake
cmake_minimum_required(VERSION 3.16)
find_program(_clang NAMES clang++ clang++-19 clang++-18 clang++-17 clang++-16 clang++-15 clang++-14 NO_CACHE)
if(NOT _clang)
  message("SKIPPED: clang++ not found")
  return()
endif()
file(REMOVE_RECURSE ${WORK})
set(_options -DCMAKE_CXX_COMPILER=${_clang} -DCMAKE_BUILD_TYPE=RelWithDebInfo
    -DSUBMOMENTS_BUILD_TESTS=ON -DSUBMOMENTS_BUILD_CLI=ON -DSUBMOMENTS_BUILD_BENCH=ON
    -DSUBMOMENTS_BUILD_GENERATOR=ON -DSUBMOMENTS_BUILD_COMPILED=ON)
if(MAKE_PROGRAM)
  list(APPEND _options -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM})
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK} -G ${GENERATOR} ${_options}
                RESULT_VARIABLE _status OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
if(NOT _status EQUAL 0)
  message(FATAL_ERROR "configuring with ${_clang} failed:\n${_out}\n${_err}")
endif()
if(_err MATCHES "CMake (Warning|Deprecation Warning)")
  message(FATAL_ERROR "configuring with ${_clang} warned:\n${_err}")
endif()
if(NOT _out MATCHES "The CXX compiler identification is Clang")
  message(FATAL_ERROR "${_clang} is not Clang:\n${_out}")
endif()
# The flags of the command's targets, as the generator wrote them.
file(GLOB_RECURSE _build_files ${WORK}/build.ninja ${WORK}/cli/*flags.make)
set(_flags_found FALSE)
foreach(_file IN LISTS _build_files)
  file(STRINGS ${_file} _lines REGEX "-Wshadow")
  if(_lines)
    set(_flags_found TRUE)
  endif()
endforeach()
if(NOT _flags_found)
  message(FATAL_ERROR "the warning flags for GCC and Clang are not on Clang's command lines (${_build_files})")
endif()
message(STATUS "configured with ${_clang}")
