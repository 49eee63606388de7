# SPDX-License-Identifier: MIT
# The packages built from this tree and used by a consumer (label packaging; scripts/test
# runs them after the main build): the Debian packages of debian/ (from this very build, not
# rebuilt), the Conan recipe conanfile.py (in a Conan home of its own), and the CMake files
# configured with Clang. A test whose tool is missing says so and is skipped.
if(SUBMOMENTS_SANITIZE OR NOT SUBMOMENTS_INSTALL)
  return()  # nothing to package: a sanitizer build, or one without the install rules
endif()

set(_skipped "SKIPPED: ")

# Debian: dpkg-buildpackage with SUBMOMENTS_BUILD_DIR naming this tree, on a copy of debian/.
if(TARGET submoments::compiled AND TARGET submoments-generate AND TARGET submoments-cli)
  add_test(NAME "packaging: Debian packages build and their consumers run"
    COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/debian -DVERSION=${PROJECT_VERSION}
      -DGENERATOR=${CMAKE_GENERATOR} -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM} -DCXX=${CMAKE_CXX_COMPILER}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/debian.cmake)
  set_tests_properties("packaging: Debian packages build and their consumers run" PROPERTIES
    LABELS packaging TIMEOUT 900 SKIP_REGULAR_EXPRESSION "${_skipped}")
endif()

# Conan 2: conan create of the recipe, without and with with_gmp (GMP from the system through
# packaging/conan/gmp-system), against a Conan home in the build tree and no remote. Conan is
# looked for when the test runs: in the virtual environment conan-venv of the build tree
# (python3 -m venv <build>/conan-venv && <build>/conan-venv/bin/pip install 'conan>=2,<3'),
# else on the PATH.
add_test(NAME "packaging: Conan package creates and its test_package runs"
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/conan
    -DVENV=${PROJECT_BINARY_DIR}/conan-venv -DVERSION=${PROJECT_VERSION} -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/conan.cmake)
set_tests_properties("packaging: Conan package creates and its test_package runs" PROPERTIES
  LABELS packaging TIMEOUT 900 SKIP_REGULAR_EXPRESSION "${_skipped}")

# The whole project (tests, command, benchmarks) configures with Clang too.
add_test(NAME "packaging: the CMake files configure with Clang"
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/clang
    -DGENERATOR=${CMAKE_GENERATOR} -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/clang_configure.cmake)
set_tests_properties("packaging: the CMake files configure with Clang" PROPERTIES
  LABELS packaging TIMEOUT 300 SKIP_REGULAR_EXPRESSION "${_skipped}")
