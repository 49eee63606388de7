# SPDX-License-Identifier: MIT
# Builds main.cpp with the flags pkg-config gives for MODULES from the .pc files under PREFIX
# (wherever they are: share/pkgconfig, lib/pkgconfig, lib/<triplet>/pkgconfig), runs it, and
# checks that it was compiled in the mode those modules ask for.
# cmake -DPKG_CONFIG=... -DCXX=... -DPREFIX=... -DMODULES=a,b -DVERSION=... -DWORK=... -P check.cmake
cmake_minimum_required(VERSION 3.16)
string(REPLACE "," ";" MODULES "${MODULES}")
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

file(GLOB_RECURSE _pc_files LIST_DIRECTORIES false ${PREFIX}/*.pc)
set(_pc_dirs)
foreach(_file IN LISTS _pc_files)
  get_filename_component(_dir ${_file} DIRECTORY)
  list(APPEND _pc_dirs ${_dir})
endforeach()
list(REMOVE_DUPLICATES _pc_dirs)
if(NOT _pc_dirs)
  message(FATAL_ERROR "no .pc files under ${PREFIX}")
endif()
string(REPLACE ";" ":" _path "${_pc_dirs}")
set(ENV{PKG_CONFIG_PATH} "${_path}")

execute_process(COMMAND ${PKG_CONFIG} --modversion submoments
                RESULT_VARIABLE _status OUTPUT_VARIABLE _version OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT _status EQUAL 0 OR NOT _version STREQUAL VERSION)
  message(FATAL_ERROR "pkg-config --modversion submoments: \"${_version}\", expected ${VERSION}")
endif()
execute_process(COMMAND ${PKG_CONFIG} --cflags --libs ${MODULES}
                RESULT_VARIABLE _status OUTPUT_VARIABLE _flags ERROR_VARIABLE _errors
                OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT _status EQUAL 0)
  message(FATAL_ERROR "pkg-config --cflags --libs ${MODULES} failed: ${_errors}")
endif()
message(STATUS "pkg-config --cflags --libs ${MODULES}: ${_flags}")
separate_arguments(_flags UNIX_COMMAND "${_flags}")

set(_expected "headers double ok")
if("submoments-compiled" IN_LIST MODULES)
  string(REPLACE "headers" "compiled" _expected "${_expected}")
endif()
set(_defines)
if("submoments-rational" IN_LIST MODULES)
  string(REPLACE "double" "exact" _expected "${_expected}")
  set(_defines -DSUBMOMENTS_PKG_CONFIG_RATIONAL)
endif()

get_filename_component(_here ${CMAKE_CURRENT_LIST_FILE} DIRECTORY)
execute_process(COMMAND ${CXX} -std=c++17 ${_defines} ${_here}/main.cpp ${_flags} -o ${WORK}/pkg_config_consumer
                RESULT_VARIABLE _status)
if(NOT _status EQUAL 0)
  message(FATAL_ERROR "the consumer did not build with the flags of pkg-config")
endif()
execute_process(COMMAND ${WORK}/pkg_config_consumer RESULT_VARIABLE _status OUTPUT_VARIABLE _out
                OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT _status EQUAL 0 OR NOT _out STREQUAL _expected)
  message(FATAL_ERROR "the consumer printed \"${_out}\" (status ${_status}), expected \"${_expected}\"")
endif()
message(STATUS "pkg-config consumer: ${_out}")
