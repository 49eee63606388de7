# SPDX-License-Identifier: MIT
# The Debian packages of debian/, from the built tree BUILD (SUBMOMENTS_BUILD_DIR: nothing is
# compiled again), on a copy of debian/ in WORK so that the sources stay as they are
# (dpkg-buildpackage writes into debian/ and the .deb files beside the source folder). Both
# packages are unpacked with dpkg -x into one root, then used there: the programs' --version,
# a CMake consumer (find_package with the generator: schemes of its own), and a pkg-config
# consumer of the compiled kernels and the exact path.
# cmake -DSOURCE=... -DBUILD=... -DWORK=... -DVERSION=... -DGENERATOR=... -DCXX=...
#       [-DMAKE_PROGRAM=...] -P debian.cmake
cmake_minimum_required(VERSION 3.16)
foreach(_tool dpkg-buildpackage dpkg-parsechangelog dpkg-deb dh pkg-config)
  find_program(_found_${_tool} ${_tool})
  if(NOT _found_${_tool})
    message("SKIPPED: ${_tool} not found (Debian: apt-get install dpkg-dev debhelper pkg-config)")
    return()
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

function(run_logged name)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${_cwd} RESULT_VARIABLE _status
                  OUTPUT_FILE ${WORK}/${name}.log ERROR_FILE ${WORK}/${name}.log)
  if(NOT _status EQUAL 0)
    file(READ ${WORK}/${name}.log _log)
    string(LENGTH "${_log}" _length)
    if(_length GREATER 6000)
      math(EXPR _from "${_length} - 6000")
      string(SUBSTRING "${_log}" ${_from} -1 _log)
    endif()
    message(FATAL_ERROR "${name} failed (${_status}); the end of ${WORK}/${name}.log:\n${_log}")
  endif()
endfunction()

# The changelog's version is the project's.
execute_process(COMMAND dpkg-parsechangelog -l ${SOURCE}/debian/changelog -S Version
                OUTPUT_VARIABLE _deb_version OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT _deb_version STREQUAL VERSION)
  message(FATAL_ERROR "debian/changelog is at version ${_deb_version}, the project at ${VERSION}")
endif()

# The packages, from the tree already built.
file(COPY ${SOURCE}/debian DESTINATION ${WORK}/source)
set(ENV{SUBMOMENTS_BUILD_DIR} ${BUILD})
set(_cwd ${WORK}/source)
run_logged(dpkg-buildpackage dpkg-buildpackage -b -us -uc)
unset(ENV{SUBMOMENTS_BUILD_DIR})

set(_root ${WORK}/root)
foreach(_package libsubmoments-dev submoments)
  file(GLOB _deb ${WORK}/${_package}_${VERSION}_*.deb)
  list(LENGTH _deb _count)
  if(NOT _count EQUAL 1)
    message(FATAL_ERROR "not one ${_package} package in ${WORK}: ${_deb}")
  endif()
  execute_process(COMMAND dpkg-deb -c ${_deb} OUTPUT_VARIABLE _contents_${_package})
  set(_cwd ${WORK})
  run_logged(dpkg-x-${_package} dpkg -x ${_deb} ${_root})
endforeach()

# Each package holds its part: the command alone in submoments, the rest in libsubmoments-dev.
foreach(_item "submoments|usr/bin/submoments" "libsubmoments-dev|usr/bin/submoments-generate"
              "libsubmoments-dev|usr/include/submoments/submoments.hpp"
              "libsubmoments-dev|usr/share/cmake/submoments/submoments-config.cmake"
              "libsubmoments-dev|usr/share/pkgconfig/submoments[.]pc"
              "libsubmoments-dev|/pkgconfig/submoments-compiled[.]pc"
              "libsubmoments-dev|usr/lib/[^\n]*libsubmoments[.]a"
              "libsubmoments-dev|usr/share/doc/libsubmoments-dev/copyright")
  string(REPLACE "|" ";" _item "${_item}")
  list(GET _item 0 _package)
  list(GET _item 1 _pattern)
  string(REGEX MATCH "[^\n]*${_pattern}\n" _line "${_contents_${_package}}")
  if(NOT _line)
    message(FATAL_ERROR "${_package} has no ${_pattern}:\n${_contents_${_package}}")
  endif()
endforeach()
if(_contents_submoments MATCHES "usr/include|usr/lib|submoments-generate")
  message(FATAL_ERROR "the submoments package holds more than the command:\n${_contents_submoments}")
endif()
if(_contents_libsubmoments-dev MATCHES "usr/bin/submoments\n")
  message(FATAL_ERROR "libsubmoments-dev holds the command:\n${_contents_libsubmoments-dev}")
endif()

# The programs, from where they were unpacked.
foreach(_program submoments submoments-generate)
  execute_process(COMMAND ${_root}/usr/bin/${_program} --version RESULT_VARIABLE _status OUTPUT_VARIABLE _out)
  if(NOT _status EQUAL 0 OR NOT _out STREQUAL "${_program} ${VERSION}\n")
    message(FATAL_ERROR "${_program} --version: status ${_status}, \"${_out}\"")
  endif()
endforeach()

# A CMake consumer: the package's config, submoments::rational and the generator.
set(_options -DCMAKE_PREFIX_PATH=${_root}/usr -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release)
if(MAKE_PROGRAM)
  list(APPEND _options -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM})
endif()
run_logged(cmake-consumer ${CMAKE_CTEST_COMMAND}
  --build-and-test ${SOURCE}/tests/package/schemes ${WORK}/consumer-schemes
  --build-generator ${GENERATOR} --build-options ${_options}
  --test-command ${CMAKE_CTEST_COMMAND} --output-on-failure)

# A pkg-config consumer: the compiled kernels' static library and GMP's gmpxx.pc.
run_logged(pkg-config-consumer ${CMAKE_COMMAND} -DPKG_CONFIG=pkg-config -DCXX=${CXX} -DPREFIX=${_root}/usr
  -DMODULES=submoments,submoments-compiled,submoments-rational -DVERSION=${VERSION}
  -DWORK=${WORK}/consumer-pkg-config -P ${SOURCE}/tests/package/pkg_config/check.cmake)
message(STATUS "the Debian packages build, unpack and serve their consumers")
