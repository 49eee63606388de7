# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.16)

# The version is written once, in version.hpp.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/include/submoments/version.hpp" _version_lines
     REGEX "#define SUBMOMENTS_VERSION_(MAJOR|MINOR|PATCH) ")
foreach(_line IN LISTS _version_lines)
  string(REGEX MATCH "SUBMOMENTS_VERSION_([A-Z]+) ([0-9]+)" _ "${_line}")
  set(_submoments_${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
endforeach()

project(submoments
  VERSION ${_submoments_MAJOR}.${_submoments_MINOR}.${_submoments_PATCH}
  DESCRIPTION "Exact area, centroid and second moments of regions bounded by subdivision curves"
  LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(SUBMOMENTS_TOP_LEVEL ON)
else()
  set(SUBMOMENTS_TOP_LEVEL OFF)
endif()

# GMP's C++ interface (SUBMOMENTS_GMP_FOUND): exact arithmetic (submoments::rational), the
# generator and the command need it.
include(cmake/submoments-gmp.cmake)
if(SUBMOMENTS_TOP_LEVEL AND SUBMOMENTS_GMP_FOUND)
  set(_submoments_command_default ON)
else()
  set(_submoments_command_default OFF)
endif()

# The headers, the generator for schemes of your own (submoments_add_scheme) wherever GMP is
# found and, at top level, the compiled kernels and the command are for everyone; the tests
# and the benchmarks are for working on submoments itself: turn them off with
# -DSUBMOMENTS_DEVELOPER=OFF (and the generator with -DSUBMOMENTS_BUILD_GENERATOR=OFF).
option(SUBMOMENTS_DEVELOPER "Build the tests and the benchmarks" ${SUBMOMENTS_TOP_LEVEL})
option(SUBMOMENTS_BUILD_TESTS "Build the test suite (needs Catch2 2, GMP, Eigen)" ${SUBMOMENTS_DEVELOPER})
option(SUBMOMENTS_BUILD_GENERATOR "Build and install submoments-generate when GMP is found" ON)
option(SUBMOMENTS_BUILD_CLI "Build and install the submoments command (needs GMP)" ${_submoments_command_default})
option(SUBMOMENTS_BUILD_BENCH "Build the benchmarks (needs Google Benchmark, GMP)" ${SUBMOMENTS_DEVELOPER})
option(SUBMOMENTS_BUILD_COMPILED "Build and install the compiled kernels, submoments::compiled"
  ${SUBMOMENTS_TOP_LEVEL})
option(SUBMOMENTS_INSTALL "Generate the install rules (cmake/install.cmake)" ${SUBMOMENTS_TOP_LEVEL})
option(SUBMOMENTS_FUZZ "Build the fuzz targets (Clang, libFuzzer) and their bounded runs as tests" OFF)
option(SUBMOMENTS_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(SUBMOMENTS_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "^(GNU|Clang|AppleClang)$")
    message(FATAL_ERROR "SUBMOMENTS_SANITIZE needs GCC or Clang, not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)

# The library: headers only, standard library only.
add_library(submoments INTERFACE)
add_library(submoments::submoments ALIAS submoments)
target_compile_features(submoments INTERFACE cxx_std_17)
target_include_directories(submoments INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# The compiled mode: the kernels of the built-in and run-time schemes compiled once, into a
# static library whose users then declare instead of instantiating them (detail/compiled/moment_kernels.hpp).
if(SUBMOMENTS_BUILD_COMPILED)
  add_library(submoments_compiled STATIC src/kernels_baseline.cpp src/kernels_avx2.cpp src/kernels_avx512.cpp)
  add_library(submoments::compiled ALIAS submoments_compiled)
  set_target_properties(submoments_compiled PROPERTIES EXPORT_NAME compiled OUTPUT_NAME submoments
    POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(submoments_compiled PUBLIC submoments)
  target_compile_definitions(submoments_compiled INTERFACE SUBMOMENTS_COMPILED)
endif()

include(cmake/install.cmake)
include(cmake/submoments-add-scheme.cmake)

if(SUBMOMENTS_BUILD_GENERATOR)
  if(TARGET submoments::rational)
    add_subdirectory(generator)
  else()
    message(STATUS "submoments: GMP (gmpxx) not found: no submoments-generate, no submoments_add_scheme")
  endif()
endif()
if(SUBMOMENTS_BUILD_CLI)
  add_subdirectory(cli)
endif()
if(SUBMOMENTS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(SUBMOMENTS_TOP_LEVEL)
    add_subdirectory(examples)  # Box2D, Chipmunk2D: each example only where its engine is found
  endif()
endif()
if(SUBMOMENTS_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
if(SUBMOMENTS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
