# SPDX-License-Identifier: MIT
# Schemes of your own with the submoments sources in the build (add_subdirectory, as
# FetchContent does): the generator is built here, the checks are those of ../schemes.
cmake_minimum_required(VERSION 3.16)
project(submoments_schemes_subdirectory LANGUAGES CXX)

set(SUBMOMENTS_SOURCE_TREE "" CACHE PATH "The submoments sources")
if(NOT EXISTS "${SUBMOMENTS_SOURCE_TREE}/CMakeLists.txt")
  message(FATAL_ERROR "set SUBMOMENTS_SOURCE_TREE to the submoments sources")
endif()
add_subdirectory(${SUBMOMENTS_SOURCE_TREE} submoments)
if(TARGET submoments_library_tests OR TARGET submoments-regenerate)
  message(FATAL_ERROR "a subproject must not build the tests or touch the sources' tables")
endif()
if(SUBMOMENTS_INSTALL)
  message(FATAL_ERROR "a subproject must not install (SUBMOMENTS_INSTALL is on)")
endif()

add_executable(schemes ${CMAKE_CURRENT_SOURCE_DIR}/../schemes/main.cpp)
target_link_libraries(schemes PRIVATE submoments::rational)
target_compile_features(schemes PRIVATE cxx_std_17)
target_compile_options(schemes PRIVATE "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall;-Wextra;-Werror>")
submoments_add_scheme(TARGET schemes NAME four-point-tenth FAMILY four-point TENSION 1/10 DEGREE 2
                      NAMESPACE my::schemes)
submoments_add_scheme(TARGET schemes NAME my_chaikin MASK 1/4 3/4 3/4 1/4 DEGREE 3 EXACT_DEGREE 2)

enable_testing()
add_test(NAME schemes COMMAND schemes)
