# SPDX-License-Identifier: MIT
# A game-engine style user of the installed package: standard library only, no exceptions,
# no RTTI, warnings as errors, strict ISO C++ (every call must be unambiguous by the standard).
cmake_minimum_required(VERSION 3.16)
project(submoments_consumer LANGUAGES CXX)

find_package(submoments 1.0 CONFIG REQUIRED)
if(TARGET submoments::rational OR TARGET submoments::eigen OR TARGET submoments::generate
   OR TARGET submoments::compiled)
  message(FATAL_ERROR "optional components must only appear when asked for")
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE submoments::submoments)
target_compile_features(consumer PRIVATE cxx_std_17)
target_compile_options(consumer PRIVATE
  "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall;-Wextra;-Werror;-pedantic-errors;-fno-exceptions;-fno-rtti>")

enable_testing()
add_test(NAME consumer COMMAND consumer)
