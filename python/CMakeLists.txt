# SPDX-License-Identifier: MIT
# The Python module submoments._core (nanobind), built by scikit-build-core from the
# pyproject.toml at the top of the sources (`pip install .`).
#
# The kernels come from an installed submoments of the sources' version when find_package finds
# one with its compiled kernels (pip install . -Ccmake.define.CMAKE_PREFIX_PATH=<prefix>, where
# <prefix> is `cmake --install <build> --prefix <prefix>`); otherwise they are compiled here from
# the sources beside this folder (slower, the same library). -DSUBMOMENTS_PYTHON_USE_INSTALLED=OFF
# always builds them from the sources. Exact arithmetic (exact=True, schemes solved at run
# time) needs GMP's gmpxx; without it the module is built without them and says so.
cmake_minimum_required(VERSION 3.16)
project(submoments_python LANGUAGES CXX)

option(SUBMOMENTS_PYTHON_USE_INSTALLED "Link an installed submoments (COMPONENTS compiled) when one is found" ON)
option(SUBMOMENTS_PYTHON_EXACT "exact=True and schemes solved at run time, when GMP (gmpxx) is found" ON)

# The version of the sources beside this folder: an installed submoments is used only when it is
# that version (its headers are those the module is written for).
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/../include/submoments/version.hpp" _version_lines
     REGEX "#define SUBMOMENTS_VERSION_(MAJOR|MINOR|PATCH) ")
foreach(_line IN LISTS _version_lines)
  string(REGEX MATCH "SUBMOMENTS_VERSION_([A-Z]+) ([0-9]+)" _ "${_line}")
  set(_submoments_${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
endforeach()
set(_submoments_version ${_submoments_MAJOR}.${_submoments_MINOR}.${_submoments_PATCH})

if(SUBMOMENTS_PYTHON_USE_INSTALLED)
  find_package(submoments ${_submoments_version} EXACT CONFIG QUIET
    COMPONENTS compiled OPTIONAL_COMPONENTS rational)
endif()
if(submoments_FOUND)
  message(STATUS "submoments (Python): the installed submoments ${submoments_VERSION} in ${submoments_DIR}")
else()
  message(STATUS "submoments (Python): compiling the library's kernels from the sources")
  set(SUBMOMENTS_DEVELOPER OFF)
  set(SUBMOMENTS_BUILD_GENERATOR OFF)
  set(SUBMOMENTS_BUILD_COMPILED ON)
  # Only what the module links is built; nothing of it is installed into the wheel (the module
  # is installed as the component "python", the only one scikit-build-core installs).
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. ${CMAKE_CURRENT_BINARY_DIR}/submoments EXCLUDE_FROM_ALL)
endif()

find_package(Python 3.9 COMPONENTS Interpreter Development.Module REQUIRED)
if(NOT nanobind_DIR)
  execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
    OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_DIR)
endif()
find_package(nanobind CONFIG REQUIRED)

# NOMINSIZE: the evaluators around the compiled kernels are compiled into the module, at the
# build type's optimisation rather than nanobind's default -Os.
nanobind_add_module(_core NOMINSIZE
  src/module.cpp
  src/results.cpp
  src/calls_double.cpp
  src/calls_float.cpp
  src/calls_exact.cpp)
target_link_libraries(_core PRIVATE submoments::compiled)
target_compile_features(_core PRIVATE cxx_std_17)
if(SUBMOMENTS_PYTHON_EXACT AND TARGET submoments::rational)
  target_link_libraries(_core PRIVATE submoments::rational)
  target_compile_definitions(_core PRIVATE SUBMOMENTS_PYTHON_EXACT=1)
elseif(SUBMOMENTS_PYTHON_EXACT)
  message(STATUS "submoments (Python): GMP (gmpxx) not found: built without exact=True and without "
                 "schemes solved at run time (Debian: apt-get install libgmp-dev)")
else()
  message(STATUS "submoments (Python): built without exact=True and schemes solved at run time "
                 "(SUBMOMENTS_PYTHON_EXACT is off)")
endif()

install(TARGETS _core LIBRARY DESTINATION submoments COMPONENT python)
