# SPDX-License-Identifier: MIT
# The Conan package through CMakeDeps: submoments::submoments, and submoments::rational when
# the package was created with with_gmp.
cmake_minimum_required(VERSION 3.16)
project(submoments_test_package LANGUAGES CXX)

option(SUBMOMENTS_WITH_GMP "The package was created with with_gmp" OFF)
find_package(submoments CONFIG REQUIRED)

add_executable(test_package main.cpp)
target_compile_features(test_package PRIVATE cxx_std_17)
if(SUBMOMENTS_WITH_GMP)
  target_link_libraries(test_package PRIVATE submoments::rational)
  target_compile_definitions(test_package PRIVATE SUBMOMENTS_TEST_PACKAGE_RATIONAL)
else()
  if(TARGET submoments::rational)
    message(FATAL_ERROR "submoments::rational without with_gmp")
  endif()
  target_link_libraries(test_package PRIVATE submoments::submoments)
endif()
