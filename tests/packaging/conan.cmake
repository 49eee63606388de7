# SPDX-License-Identifier: MIT
# The Conan 2 recipe: conan create of conanfile.py without and with the option with_gmp (GMP
# from the system, through the recipe packaging/conan/gmp-system created first), each running
# test_package. Everything happens in WORK: a copy of the files the recipes export (Conan
# writes test_package/build and CMakeUserPresets.json beside the recipe) and a Conan home of
# its own (CONAN_HOME), with no remote (-nr): the user's Conan cache is not read or written.
# Conan is that of the virtual environment VENV, else the one on the PATH.
# cmake -DSOURCE=... -DWORK=... -DVERSION=... -DGENERATOR=... [-DVENV=...] -P conan.cmake
cmake_minimum_required(VERSION 3.16)
find_program(_conan conan HINTS ${VENV}/bin NO_CACHE)
if(NOT _conan)
  message("SKIPPED: conan not found (python3 -m venv ${VENV} && ${VENV}/bin/pip install 'conan>=2,<3')")
  return()
endif()
execute_process(COMMAND ${_conan} --version OUTPUT_VARIABLE _conan_version OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT _conan_version MATCHES "Conan version 2\\.")
  message(FATAL_ERROR "${_conan} is not Conan 2: ${_conan_version}")
endif()

file(REMOVE_RECURSE ${WORK})
set(_recipe ${WORK}/recipe)
file(MAKE_DIRECTORY ${_recipe})
file(COPY ${SOURCE}/conanfile.py ${SOURCE}/LICENSE ${SOURCE}/include DESTINATION ${_recipe})
file(COPY ${SOURCE}/test_package DESTINATION ${_recipe}
     PATTERN build EXCLUDE PATTERN CMakeUserPresets.json EXCLUDE)
file(COPY ${SOURCE}/packaging/conan DESTINATION ${_recipe}/packaging)
set(ENV{CONAN_HOME} ${WORK}/home)

function(conan name)
  execute_process(COMMAND ${_conan} ${ARGN} WORKING_DIRECTORY ${_recipe} RESULT_VARIABLE _status
                  OUTPUT_VARIABLE _out ERROR_VARIABLE _out)
  file(WRITE ${WORK}/${name}.log "${_out}")
  if(NOT _status EQUAL 0)
    message(FATAL_ERROR "conan ${ARGN} failed (${_status}):\n${_out}")
  endif()
  set(_conan_output "${_out}" PARENT_SCOPE)
endfunction()

conan(profile profile detect)
# test_package builds with the generator of this tree.
set(_conf -c tools.cmake.cmaketoolchain:generator=${GENERATOR})

conan(create-headers create . --build=missing -nr ${_conf})
if(NOT _conan_output MATCHES "submoments ${VERSION}: area 8/9 in double")
  message(FATAL_ERROR "test_package did not report the area:\n${_conan_output}")
endif()

conan(create-gmp create packaging/conan/gmp-system -nr ${_conf})
conan(create-with-gmp create . --build=missing -nr -o submoments/*:with_gmp=True ${_conf})
if(NOT _conan_output MATCHES "submoments ${VERSION}: area 8/9, exactly and in double")
  message(FATAL_ERROR "test_package with with_gmp did not report the exact area:\n${_conan_output}")
endif()
message(STATUS "conan create: submoments/${VERSION} without and with with_gmp, test_package passed")
