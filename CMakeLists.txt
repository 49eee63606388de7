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

# Everything but the headers is for working on submoments itself; turn it all off with
# -DSUBMOMENTS_DEVELOPER=OFF to just install the headers.
option(SUBMOMENTS_DEVELOPER "Build the tests, the generator, the command and the benchmarks" ${SUBMOMENTS_TOP_LEVEL})
option(SUBMOMENTS_BUILD_TESTS "Build the test suite (needs Catch2 2, GMP, Eigen)" ${SUBMOMENTS_DEVELOPER})
option(SUBMOMENTS_BUILD_GENERATOR "Build the table generator (needs GMP)" ${SUBMOMENTS_DEVELOPER})
option(SUBMOMENTS_BUILD_CLI "Build the submoments command (needs GMP)" ${SUBMOMENTS_DEVELOPER})
option(SUBMOMENTS_BUILD_BENCH "Build the benchmarks (needs Google Benchmark, GMP)" ${SUBMOMENTS_DEVELOPER})
option(SUBMOMENTS_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(SUBMOMENTS_SANITIZE)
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

include(cmake/install.cmake)

if(SUBMOMENTS_BUILD_GENERATOR)
  add_subdirectory(generator)
endif()
if(SUBMOMENTS_BUILD_CLI)
  add_subdirectory(cli)
endif()
if(SUBMOMENTS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SUBMOMENTS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
